"""Exceptions of neatbiped: one class per C status code, all derived from NeatBipedError.

Each class also derives from the closest built-in exception (ValueError for invalid arguments,
OSError for I/O, ...), so ordinary ``except ValueError`` code works too. The text of the
exception is the C library's message (it names the field, value or file)."""


class NeatBipedError(Exception):
    """Base class of every error raised by the library; ``status`` is the C nb_status code."""

    status = 11  # NB_ERR_INTERNAL unless a subclass says otherwise
    status_name = "NB_ERR_INTERNAL"

    @property
    def message(self):
        """The C library's message."""
        return self.args[0] if self.args else ""


class InvalidArgError(NeatBipedError, ValueError):
    """NB_ERR_INVALID_ARG: a missing object, a value out of range, NaN where a number is needed."""
    status, status_name = 1, "NB_ERR_INVALID_ARG"


class NoMemError(NeatBipedError, MemoryError):
    """NB_ERR_NOMEM: an allocation failed; the object is unchanged."""
    status, status_name = 2, "NB_ERR_NOMEM"


class IOFailedError(NeatBipedError, OSError):
    """NB_ERR_IO: a file could not be opened, read, written or renamed."""
    status, status_name = 3, "NB_ERR_IO"


class ParseError(NeatBipedError, ValueError):
    """NB_ERR_PARSE: malformed or truncated JSON."""
    status, status_name = 4, "NB_ERR_PARSE"


class SchemaError(NeatBipedError, ValueError):
    """NB_ERR_SCHEMA: well-formed JSON with a missing, mistyped or out-of-range field."""
    status, status_name = 5, "NB_ERR_SCHEMA"


class VersionError(NeatBipedError, ValueError):
    """NB_ERR_VERSION: a schema version this library does not read."""
    status, status_name = 6, "NB_ERR_VERSION"


class NotFoundError(NeatBipedError, LookupError):
    """NB_ERR_NOT_FOUND: an unknown name (morphology, field, ...)."""
    status, status_name = 7, "NB_ERR_NOT_FOUND"


class StateError(NeatBipedError, RuntimeError):
    """NB_ERR_STATE: not allowed in the object's current state (stale genome view, object busy in
    another thread, read-only biped of a trial, statistics before the first advance, ...)."""
    status, status_name = 8, "NB_ERR_STATE"


class UnstableError(NeatBipedError, ArithmeticError):
    """NB_ERR_UNSTABLE: the physics diverged; the Biped must be discarded."""
    status, status_name = 9, "NB_ERR_UNSTABLE"


class BufferError_(NeatBipedError, BufferError):
    """NB_ERR_BUFFER: a buffer is too small."""
    status, status_name = 10, "NB_ERR_BUFFER"


class InternalError(NeatBipedError, RuntimeError):
    """NB_ERR_INTERNAL: a bug or an unexpected exception in a backend."""
    status, status_name = 11, "NB_ERR_INTERNAL"


# Indexed by status code; read by the extension (neatbiped_python.i) when it raises.
_BY_STATUS = (NeatBipedError, InvalidArgError, NoMemError, IOFailedError, ParseError, SchemaError, VersionError,
              NotFoundError, StateError, UnstableError, BufferError_, InternalError)

__all__ = [c.__name__ for c in _BY_STATUS]
