"""``mdof.Error``: bad input (a problem file, an answer file, a built problem), with the
place it points at; and ``mdof.InputWarning``, what the input's dimensional analysis remarks."""

from __future__ import annotations

from typing import Optional


class Error(Exception):
    """Bad input, as the command line reports it with exit status 2.

    ``str(error)`` is the screen ``mdof solve`` prints: the message, the file, line, column
    and key, the line of the file with a caret under the place, and the help line.

    Attributes:
        message: What went wrong, one line.
        file: The file it concerns (``problem.toml`` for a problem given as text,
            ``answers.toml`` for an answer file given as text, ``built problem`` for a
            problem built with ``mdof.Problem``), or None.
        line: The 1-based line in that file, or None.
        column: The 1-based column (in characters), or None.
        key: The key of the value concerned (``energies.potential``), or None.
        help: What to do about it, or None.
    """

    def __init__(
        self,
        message: str,
        file: Optional[str] = None,
        line: Optional[int] = None,
        column: Optional[int] = None,
        key: Optional[str] = None,
        help: Optional[str] = None,
        screen: Optional[str] = None,
    ) -> None:
        super().__init__(message)
        self.message = message
        self.file = file
        self.line = line
        self.column = column
        self.key = key
        self.help = help
        self.screen = screen if screen is not None else f"error: {message}"

    def __str__(self) -> str:
        return self.screen

    def __repr__(self) -> str:
        where = ""
        if self.file is not None:
            where = f", file={self.file!r}"
            if self.line is not None:
                where += f", line={self.line}, column={self.column}"
        if self.key is not None:
            where += f", key={self.key!r}"
        return f"mdof.Error({self.message!r}{where})"

    def __reduce__(self):  # picklable, for multiprocessing
        return (
            type(self),
            (self.message, self.file, self.line, self.column, self.key, self.help, self.screen),
        )


class InputWarning(UserWarning):
    """A remark of the input's dimensional analysis (a bare number read in SI units), as
    the command line prints it on standard error; the solution is given all the same."""
