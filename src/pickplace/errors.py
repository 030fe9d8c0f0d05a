"""The package's exception types.

Every error a user can cause by giving bad input is an :class:`InputError`; the CLI prints its message
as one line and exits with status 2. :class:`CheckFailed` is a check that ran and found a problem
(exit status 1).
"""

__all__ = ["PickplaceError", "InputError", "OutputError", "CheckFailed"]


class PickplaceError(Exception):
    """Base class of all pickplace errors."""


class InputError(PickplaceError):
    """Bad input: a missing or malformed file, an unknown name, a value out of range.

    The message names the file (or flag) and says what to fix.
    """


class OutputError(InputError):
    """An output that cannot be written where it was asked for: a folder in the way, no permission, a
    full disk, or a destination that would destroy something pickplace did not write. Nothing was
    replaced; the earlier file or folder is as it was.
    """


class CheckFailed(PickplaceError):
    """A check ran to completion and failed (e.g. home configuration in collision)."""
