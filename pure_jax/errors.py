"""One error type for everything a user can get wrong.

Commands catch :class:`InputError` at the top and print its one-line message
(``file: field: problem``) with a non-zero exit, never a traceback.
"""
from __future__ import annotations


class InputError(ValueError):
    """A malformed input file or flag.

    Args:
      source: the file (or ``--flag``) at fault.
      field: the field, row/column, array or key inside it ("" when the whole
        source is at fault).
      problem: what is wrong, in words a user can act on.
    """

    def __init__(self, source: str, field: str, problem: str):
        self.source, self.field, self.problem = str(source), str(field), str(problem)
        where = f"{self.source}: {self.field}" if self.field else self.source
        super().__init__(f"{where}: {self.problem}")
