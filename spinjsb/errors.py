"""Exception types shared by the package.

Every error a user can cause carries a one-line message that names the file, field or row and
what is wrong; the command line prints it and exits with code 2 (bad input) or 1 (a solver that
did not converge), without a traceback.
"""
from __future__ import annotations

__all__ = ["SpinJSBError", "InputError", "ConvergenceError", "LookupRangeError"]


class SpinJSBError(Exception):
    """Base class of the package's own errors."""


class InputError(SpinJSBError, ValueError):
    """Bad user input: a missing or malformed file, field or value (exit code 2)."""


class ConvergenceError(SpinJSBError):
    """A solver did not converge (exit code 1).  ``result`` holds the best iterate."""

    def __init__(self, message: str, result=None):
        super().__init__(message)
        self.result = result


class LookupRangeError(SpinJSBError, ValueError):
    """A table lookup left the data's range under the 'raise' policy."""
