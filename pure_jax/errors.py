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
        source, field, problem = (_one_line(x) for x in (self.source, self.field, self.problem))
        where = f"{source}: {field}" if field else source
        super().__init__(f"{where}: {problem}")


def _one_line(text: str) -> str:
    """``text`` with every character that is not printable (a newline, a tab, a NUL, a line
    separator) written as its escape, so that a message stays one line whatever a file holds
    (a parameter name with a newline in it, say)."""
    return "".join(c if c.isprintable() else repr(c)[1:-1] for c in text)
