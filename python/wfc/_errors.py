"""The exceptions of wfc: one WfcError subclass per stable error name of the C++ library.

The names and codes are those of ``wfc::Error`` (codec/include/wfc/wfc.h) and of the CLI's exit
codes (10 + code). The extension raises them through :func:`from_status`.
"""

from __future__ import annotations

from typing import Dict, Type


class WfcError(Exception):
    """An error of the wfc library. ``name`` is the stable lower_snake_case name
    (``"checksum_mismatch"``), ``code`` the stable number of ``wfc::Error``,
    ``message`` says where and why."""

    name: str = "unknown_error"
    code: int = -1

    def __init__(self, message: str, *, name: str | None = None, code: int | None = None) -> None:
        super().__init__(message)
        self.message = message
        if name is not None:
            self.name = name
        if code is not None:
            self.code = code

    def __str__(self) -> str:
        return f"{self.message} ({self.name})"

    def __reduce__(self):  # picklable with name and code (Dask sends errors between processes)
        return (_rebuild, (type(self).__name__, self.message, self.name, self.code))


def _rebuild(class_name: str, message: str, name: str, code: int) -> WfcError:
    cls = globals().get(class_name, WfcError)
    return cls(message, name=name, code=code)


# Python's own exception kinds are bases too where one fits, so that
# `except ValueError` and `except OSError` catch what they should.
class InvalidArgument(WfcError, ValueError):
    """The caller passed options or arrays the API refuses (wrong shape or dtype, a level out of range)."""
    name, code = "invalid_argument", 1


class InvalidMesh(WfcError, ValueError):
    """The mesh breaks the rules: an index out of range, a NaN or infinite coordinate."""
    name, code = "invalid_mesh", 2


class Unrepresentable(WfcError, ValueError):
    """A valid mesh that the format cannot carry (e.g. more cells than the grid allows)."""
    name, code = "unrepresentable", 3


class Truncated(WfcError):
    """The stream ends before a field it announces."""
    name, code = "truncated", 4


class BadMagic(WfcError):
    """Not a wfc stream."""
    name, code = "bad_magic", 5


class UnsupportedVersion(WfcError):
    """A format version this decoder does not read."""
    name, code = "unsupported_version", 6


class ReservedBitsSet(WfcError):
    """A reserved field is not zero."""
    name, code = "reserved_bits_set", 7


class ChecksumMismatch(WfcError):
    """The header or a stream's CRC-32 differs."""
    name, code = "checksum_mismatch", 8


class CorruptStream(WfcError):
    """Bytes that no encoder writes."""
    name, code = "corrupt_stream", 9


class TrailingBytes(WfcError):
    """Bytes after the last stream."""
    name, code = "trailing_bytes", 10


class LimitExceeded(WfcError):
    """A count or the work is above the caller's DecodeLimits."""
    name, code = "limit_exceeded", 11


class DecompressionFailed(WfcError):
    """A stream's compressed frame could not be decompressed."""
    name, code = "decompression_failed", 12


class IoError(WfcError, OSError):
    """A file could not be read or written."""
    name, code = "io_error", 13


class UnsupportedFileFormat(WfcError, ValueError):
    """A mesh file extension (or format name) wfc does not know."""
    name, code = "unsupported_file_format", 14


class MalformedFile(WfcError):
    """A mesh file that cannot be parsed."""
    name, code = "malformed_file", 15


class StrictViolation(WfcError):
    """A mesh file the loader would have to change or drop something of, read
    strictly (the CLI's --strict)."""
    name, code = "strict_violation", 16


ERROR_CLASSES: Dict[str, Type[WfcError]] = {
    cls.name: cls
    for cls in (InvalidArgument, InvalidMesh, Unrepresentable, Truncated, BadMagic, UnsupportedVersion,
                ReservedBitsSet, ChecksumMismatch, CorruptStream, TrailingBytes, LimitExceeded,
                DecompressionFailed, IoError, UnsupportedFileFormat, MalformedFile, StrictViolation)
}


def from_status(code: int, name: str, message: str) -> WfcError:
    """The exception for a failed wfc::Status (called by the extension). A name
    this package does not know yet (a newer library) gives a plain WfcError."""
    return ERROR_CLASSES.get(name, WfcError)(message, name=name, code=code)
