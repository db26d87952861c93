"""The command groups of `prismgen`: each module defines register(subparsers)."""
