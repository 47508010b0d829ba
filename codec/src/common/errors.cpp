#include "wfc/wfc.h"

namespace wfc {

const char* errorName(Error error) {
  switch (error) {
    case Error::kOk: return "ok";
    case Error::kInvalidArgument: return "invalid_argument";
    case Error::kInvalidMesh: return "invalid_mesh";
    case Error::kUnrepresentable: return "unrepresentable";
    case Error::kTruncated: return "truncated";
    case Error::kBadMagic: return "bad_magic";
    case Error::kUnsupportedVersion: return "unsupported_version";
    case Error::kReservedBitsSet: return "reserved_bits_set";
    case Error::kChecksumMismatch: return "checksum_mismatch";
    case Error::kCorruptStream: return "corrupt_stream";
    case Error::kTrailingBytes: return "trailing_bytes";
    case Error::kLimitExceeded: return "limit_exceeded";
    case Error::kDecompressionFailed: return "decompression_failed";
    case Error::kIoError: return "io_error";
    case Error::kUnsupportedFileFormat: return "unsupported_file_format";
    case Error::kMalformedFile: return "malformed_file";
    case Error::kStrictViolation: return "strict_violation";
  }
  return "unknown_error";
}

}  // namespace wfc
