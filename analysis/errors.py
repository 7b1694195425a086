"""The one error type of the analysis package: unusable input, located."""

from __future__ import annotations


class DataError(ValueError):
    """Input that cannot be analysed, with the file (and line) where it was found.

    Parameters
    ----------
    file : str
        The file or folder at fault.
    message : str
        What was expected and what was found.
    line : int, optional
        1-based line number in ``file`` (0 when it does not apply).
    """

    def __init__(self, file: str, message: str, line: int = 0):
        self.file = str(file)
        self.line = int(line)
        self.message = message
        where = f"{self.file}:{self.line}" if self.line else self.file
        super().__init__(f"{where}: {message}")
