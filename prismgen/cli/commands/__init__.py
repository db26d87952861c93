"""The commands of `prismgen`: each module defines configure_<command>(parser) for the
commands prismgen.cli.app.COMMANDS lists under it, and their cmd_* functions."""
