"""The `prismgen` command line: the parser, one module per command group, and CLI-only input
checks.
"""
