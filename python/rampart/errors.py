"""The exceptions rampart raises (docs/python.md, "Errors").

Every error of rampart's C++ code arrives as a subclass of :class:`Error`:

- :class:`InputError` (also a ``ValueError``): bad input -- a file, an argument, a specification.
  ``file``, ``line`` and ``column`` say where when known (``None`` otherwise); ``message`` is the
  problem without the location; ``str(e)`` is the whole "file:line:column: problem".
- :class:`InternalError` (also a ``RuntimeError``): a broken invariant inside rampart, a bug;
  ``file`` and ``line`` name the source line of the failed check.

Arguments of the wrong Python type, numpy dtype or shape raise ``TypeError`` or ``ValueError``
naming the argument, before any C++ code runs.
"""


class Error(Exception):
    """An error reported by rampart: where (file, line, column; each None if unknown) and what."""

    def __init__(self, text, message=None, file=None, line=None, column=None):
        super().__init__(text)
        self.message = text if message is None else message
        self.file = file
        self.line = line
        self.column = column


class InputError(Error, ValueError):
    """Bad user input: a file, an argument or a specification rampart cannot accept."""


class InternalError(Error, RuntimeError):
    """A broken invariant inside rampart (a bug in rampart, not the caller's fault)."""
