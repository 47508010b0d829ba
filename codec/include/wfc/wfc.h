// wfc: the wire-frame mesh codec. Public interface.
//
// A triangle mesh is stored as its vertices and its edges only; the decoder
// rebuilds the faces from the edge graph (format-spec/wfc-format.md, section
// "Face reconstruction") and applies the few corrections the encoder wrote, so
// the decoded face multiset always equals the encoded one.
//
// This header names no dependency's type (the codec has none beyond the C++
// standard library): callers link wfc and see
// only the standard library.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "wfc/export.h"

namespace wfc {

// What a vertex attribute is (format-spec 16). The kind decides how the
// encoder quantizes and predicts it: normals as directions on an octahedral
// grid, predicted from the decoded faces; texture coordinates, colours and
// generic values on a grid of their own, predicted along the faces like the
// positions.
enum class AttributeKind : uint8_t { kNormal = 0, kTexCoord = 1, kColor = 2, kGeneric = 3 };

// The type of each component, as the file or the caller gave it; decoding
// gives the same type back.
enum class AttributeType : uint8_t {
  kFloat32 = 0,
  kInt8 = 1,
  kUint8 = 2,
  kInt16 = 3,
  kUint16 = 4,
  kInt32 = 5,
  kUint32 = 6,
};

// Bytes of one component of a type (4 for float32).
WFC_API size_t attributeTypeSize(AttributeType type);
// Stable lower_snake_case names: "normal", "texcoord", "color", "generic";
// "float32", "int8", "uint8", "int16", "uint16", "int32", "uint32".
WFC_API const char* attributeKindName(AttributeKind kind);
WFC_API const char* attributeTypeName(AttributeType type);

// One value per vertex, of 1 to 4 components. data holds the values vertex
// after vertex, each component in the machine's byte order (values<T>()
// views them typed). The name is free text (at most 255 bytes) that the
// stream carries: the mesh-file library uses "normal", "texcoord",
// "texcoord1", ..., "color", and a generic attribute's file property name.
struct VertexAttribute {
  std::string name;
  AttributeKind kind = AttributeKind::kGeneric;
  AttributeType type = AttributeType::kFloat32;
  uint32_t components = 1;
  std::vector<uint8_t> data;

  size_t valueCount() const { return data.size() / (attributeTypeSize(type) * components); }
  template <typename T> T* values() { return reinterpret_cast<T*>(data.data()); }
  template <typename T> const T* values() const { return reinterpret_cast<const T*>(data.data()); }
};

// A triangle mesh as flat arrays. positions holds x,y,z per vertex; triangles
// holds three vertex indices per face, in the face's winding order;
// attributes, each with one value per vertex, travel with their vertex.
struct Mesh {
  std::vector<float> positions;
  std::vector<uint32_t> triangles;
  std::vector<VertexAttribute> attributes;

  size_t vertexCount() const { return positions.size() / 3; }
  size_t triangleCount() const { return triangles.size() / 3; }
};

// Error codes. The numeric values are stable: they are part of the CLI's exit
// codes and of scripts that read them. New codes are appended, never renumbered.
enum class Error : int {
  kOk = 0,
  kInvalidArgument = 1,      // the caller passed options or a mesh the API refuses
  kInvalidMesh = 2,          // the mesh breaks the rules (index out of range, NaN, ...)
  kUnrepresentable = 3,      // valid mesh that this format cannot carry (e.g. grid overflow)
  kTruncated = 4,            // the stream ends before a field it announces
  kBadMagic = 5,             // not a wfc stream
  kUnsupportedVersion = 6,   // a format version this decoder does not know
  kReservedBitsSet = 7,      // a reserved field is not zero
  kChecksumMismatch = 8,     // the CRC-32 over the whole stream differs
  kCorruptStream = 9,        // bytes that no encoder writes (bad varint, bad index, ...)
  kTrailingBytes = 10,       // bytes after the last stream
  kLimitExceeded = 11,       // a count is above the caller's DecodeLimits
  kDecompressionFailed = 12, // format 4 only (zstd frames); no longer returned
  kIoError = 13,             // a file could not be read or written
  kUnsupportedFileFormat = 14, // unknown mesh file extension
  kMalformedFile = 15,       // a mesh file that cannot be parsed
  kStrictViolation = 16,     // --strict (the CLI): the input would lose or change data, which
                             // a warning names (wfc/mesh_io.h MeshNotice)
};

// Stable lower_snake_case name of an error ("checksum_mismatch").
WFC_API const char* errorName(Error error);

// The format version encode() writes and the only one decode() reads
// (format-spec 1.3: until a release is tagged, a format change replaces it).
WFC_API uint32_t formatVersion();

// An error value with a human-readable message saying where and why.
struct Status {
  Error code = Error::kOk;
  std::string message;

  bool ok() const { return code == Error::kOk; }
  static Status success() { return Status{}; }
  static Status failure(Error code, std::string message) { return Status{code, std::move(message)}; }
};

// Which face reconstruction the decoder runs (format-spec section 6).
enum class Reconstruction : uint8_t {
  kPaper = 0,      // Skala's staged algorithm (seed section 5), stages 1 to 4
  kPropagate = 1,  // constraint propagation with decision bits (the default)
};

struct EncodeOptions {
  // Position quantization bits, 1..30, on Draco's grid: a cube whose side is
  // the largest bounding-box extent, step = extent / (2^bits - 1).
  int quantization_bits = 14;
  // Keep float32 positions bit for bit instead of quantizing.
  bool lossless_positions = false;
  // Use the caller's grid (origin, step) instead of the bounding-box grid, so
  // that chunks of one model share a grid. Ignored when lossless_positions.
  bool explicit_grid = false;
  float grid_origin[3] = {0.0f, 0.0f, 0.0f};
  double grid_step = 0.0;
  // Compression effort, 0 (fastest) to 10 (smallest), like Draco's -cl:
  // from level 5 on the vertex stream is also tried with coordinate
  // snapping (format-spec 9.1.6) when at least 2% of the coordinates have
  // an equal neighbour on their axis, which shrinks CAD meshes and costs a
  // second vertex pass; from level 8 on it
  // predicts the vertices in prediction order (9.1.2), about 3% smaller and
  // slower to decode; level 10 tries both orders and keeps the smaller.
  int level = 7;
  // Attribute quantization, as Draco's draco_encoder -qn, -qt, -qg (and its
  // defaults); 0 keeps an attribute's float32 values bit for bit. Integer
  // attributes (8-bit colours among them) are always exact.
  //   normal_bits 0 or 2..16: normals as directions on an octahedral grid
  //     of 2^bits - 1 steps per side (format-spec 16.4): within 5 / 2^bits
  //     radians of the input's direction, decoded at length 1 whatever the
  //     input's length (as Draco; a zero normal decodes as some unit vector).
  //   texcoord_bits, color_bits, generic_bits 0 or 1..30: each float
  //     attribute on a grid whose step is its largest per-component extent
  //     / (2^bits - 1); decoded values within half a step.
  // lossless_positions does not change these: --lossless in the CLI sets
  // them all to 0.
  int normal_bits = 8;
  int texcoord_bits = 10;
  int color_bits = 8;
  int generic_bits = 8;
  // Preserve vertex order, face order and the first corner of each face.
  bool keep_order = false;
  Reconstruction reconstruction = Reconstruction::kPropagate;
};

// Caller limits, checked against the header before anything is decoded.
// The defaults suit a service that decodes untrusted streams: a stream whose
// counts ask for more than 2 GiB of working memory is refused with
// kLimitExceeded before any allocation.
struct DecodeLimits {
  uint64_t max_vertices = uint64_t(1) << 28;
  uint64_t max_triangles = uint64_t(1) << 29;
  uint64_t max_edges = uint64_t(1) << 29;
  // The decoder's working memory, at most (format-spec 13): the header's
  // counts take about 96 bytes per vertex, 72 per edge and 40 per triangle,
  // checked before anything is decoded; each 3-cycle the listing then finds
  // takes 40 more, and the listing stops with kLimitExceeded when they would
  // pass the budget; the propagation's phase 2 (candidates left undecided,
  // on volume and other non-manifold meshes) is charged from its counts
  // before it allocates, kLimitExceeded too. A closed mesh of 4M triangles
  // needs about 0.95 GB (236 bytes per triangle); the default admits about
  // 9M triangles.
  uint64_t max_memory_bytes = uint64_t(2) << 30;
  // 3-cycles of the edge graph the decoder may list; 0 means the default,
  // 4 * edge_count + 1024, far above any real mesh (false triangles are rare)
  // and far below what a hostile dense graph would ask for.
  uint64_t max_candidates = 0;
  // Steps of the 3-cycle listing, and separately of the propagating
  // reconstruction's link rule; 0 means the default, 1024 * edge_count + 2^22:
  // real meshes take a few per edge, while a small hostile stream (dense
  // cliques, triangle-free dense graphs) could otherwise run for hours.
  uint64_t max_work = 0;
};

// What a stream's header says, without decoding its streams.
struct StreamInfo {
  static constexpr int kStreamCount = 6;
  uint32_t format_version = 0;
  bool keep_order = false;
  bool lossless_positions = false;
  bool copies = false;  // the vertex stream codes copies of earlier cells (format-spec 9.1.8)
  int quantization_bits = 0;
  Reconstruction reconstruction = Reconstruction::kPropagate;
  uint64_t vertex_count = 0;
  uint64_t triangle_count = 0;
  uint64_t edge_count = 0;
  uint64_t correction_count = 0;  // candidates removed + added + explicit faces (format-spec 7)
  float grid_origin[3] = {0, 0, 0};
  double grid_step = 0;
  // Per stream (order: vertex, edge, correction, winding, order, hint): its
  // bytes in the file. Streams are stored as coded, so the two are equal
  // (raw_bytes stays for callers of format 4's split).
  const char* stream_names[kStreamCount] = {"vertex", "edge", "correction", "winding", "order", "hint"};
  uint64_t stored_bytes[kStreamCount] = {0, 0, 0, 0, 0, 0};
  uint64_t raw_bytes[kStreamCount] = {0, 0, 0, 0, 0, 0};
  uint64_t header_bytes = 0;
  uint64_t total_bytes = 0;
  // The vertex attributes (format-spec 16), in stream order.
  struct Attribute {
    std::string name;
    AttributeKind kind = AttributeKind::kGeneric;
    AttributeType type = AttributeType::kFloat32;
    uint32_t components = 1;
    const char* coding = "";  // "raw", "grid", "integer", "octahedral"
    int bits = 0;             // grid and octahedral: quantization bits
    uint64_t bytes = 0;       // its stream's bytes
  };
  std::vector<Attribute> attributes;
};

// What the encoder did, for reports (wfc info, wfc check, the benchmark).
struct EncodeReport {
  StreamInfo info;
  uint64_t candidate_triangles = 0;   // 3-cycles of the edge graph
  uint64_t accepted_per_stage[4] = {0, 0, 0, 0};  // paper stages 1..3 accept; [3] = stage 4 rejects
  Reconstruction reconstruction = Reconstruction::kPropagate;  // what the stream's decoder runs: the
                                      // requested one, or paper where propagate would exceed the work limit
  uint64_t decisions = 0;             // propagate: candidates settled by a decision bit
  uint64_t listed_edges = 0;          // propagate: edges whose face count the hint stream lists
  uint64_t false_accepted = 0;        // reconstructed triangles that are not faces (the corrections remove them)
  uint64_t faces_missed = 0;          // distinct faces the reconstruction missed
  uint64_t duplicate_copies = 0;      // added copies of faces that occur more than once (no
                                      // reconstruction can see them: a 3-cycle is one candidate)
  uint64_t added_from_candidates = 0; // faces the reconstruction missed (3-cycles)
  uint64_t added_explicit = 0;        // faces with a repeated vertex, sent as triples
  uint64_t winding_exceptions = 0;    // faces whose orientation propagation gets wrong
  uint64_t left_undecided = 0;        // candidates no stage decided (rejected)
  uint64_t open_border_vertices = 0;  // paper's border check: odd border degree after reconstruction
  double reconstruction_seconds = 0;  // 3-cycle listing + reconstruction, as the decoder runs them
};

// Encode mesh into out (replaced). Deterministic: the same mesh and options
// give the same bytes.
WFC_API Status encode(const Mesh& mesh, const EncodeOptions& options, std::vector<uint8_t>& out,
              EncodeReport* report = nullptr);

// Decode a whole stream. On error, out is left empty.
WFC_API Status decode(const uint8_t* data, size_t size, const DecodeLimits& limits, Mesh& out);

// Read and check only the header (and its checksum).
WFC_API Status readInfo(const uint8_t* data, size_t size, StreamInfo& info);

// Merges the copies of each vertex, as Draco's encoder does: vertices whose
// float32 positions are bitwise equal and whose values of every attribute
// are bitwise equal too become the first of them (so attributes are kept,
// and seam copies with different texture coordinates or normals stay
// apart); the survivors keep their input order, the triangles are remapped,
// no vertex is dropped for being unreferenced, and faces are neither
// dropped nor reordered. This gives up vertex identity: the mesh has fewer
// vertices and other indices, so encode() then no longer reproduces the
// caller's original mesh. merged_count (optional) gets the vertices merged
// away. kInvalidMesh, with mesh unchanged, for a corner index out of range or
// an attribute without one value per vertex.
WFC_API Status weldVertices(Mesh& mesh, size_t* merged_count = nullptr);

// What encode() with these options would need (candidates, decisions,
// corrections, winding exceptions), without writing a stream. The counts of
// the propagating reconstruction depend on the canonical vertex order, hence
// on the options' grid; the paper's do not.
WFC_API Status analyze(const Mesh& mesh, const EncodeOptions& options, EncodeReport& report);

}  // namespace wfc
