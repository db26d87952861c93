"""Exceptions with messages meant for a person, not a traceback."""

from __future__ import annotations

# Exit codes of every prismgen command (README, "Exit codes").
EXIT_OK = 0
EXIT_NOT_CONVERGED = 1  # ran, but did not converge / the target was not reached
EXIT_BAD_INPUT = 2  # bad file, flag, value or output path
EXIT_INFEASIBLE = 3  # converged, but the posture is not one the robot can have
EXIT_HARDWARE = 4  # hardware fault: a safety stop, an unreachable device


class PrismgenError(Exception):
    """Any error prismgen reports to the user (the CLI prints it and exits `exit_code`)."""

    exit_code = EXIT_BAD_INPUT


class SchemaError(PrismgenError):
    """A user file (topology, rig config, sweep spec) is unreadable or malformed.

    Names the file, line, column and field path; the message is always one line:
    `file:line:col: [field.path] what is wrong`.
    """

    unnamed = "<input>"  # the file's name in the message when it has none (text, not a file)

    def __init__(
        self,
        message: str,
        path: str | None = None,
        line: int | None = None,
        column: int | None = None,
        field: str | None = None,
    ) -> None:
        self.message = " ".join(str(message).split())  # always one line
        self.path = path
        self.line = line
        self.column = column
        self.field = field
        super().__init__(self.__str__())

    def __str__(self) -> str:
        where = self.path or self.unnamed
        if self.line is not None:
            where += f":{self.line}"
            if self.column is not None:
                where += f":{self.column}"
        field = f" [{self.field}]" if self.field else ""
        return f"{where}:{field} {self.message}"


class TopologyError(SchemaError):
    """A topology file is malformed. Names the file, line, column and field path."""

    unnamed = "<topology>"


class GeneratedCodeError(PrismgenError):
    """Generated code is missing, stale or was edited by hand."""


class SolverInputError(PrismgenError):
    """A bad --set override, target or motion file."""
