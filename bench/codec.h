// The interface every measured codec implements: wfc at each level and
// reconstruction, and the peers (Draco, meshoptimizer + zstd, the naive zstd
// baseline). The runner converts the input once per mesh and quantization
// (setInput, untimed), times encode and decode, and checks the decoded mesh
// (verify, untimed).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "mesh_comparison.h"
#include "wfc/wfc.h"

namespace wfc_bench {

struct CodecInfo {
  std::string name;            // column name: "wfc-L7", "draco-cl7", "meshopt+zstd19", "naive+zstd19"
  std::string family;          // "wfc", "draco", "meshopt", "naive"
  int level = -1;              // wfc --level, Draco -cl, or the zstd level
  std::string reconstruction;  // wfc only: "paper", ...
  // wfc must give back exactly its input (wfc::verifyDecoded); a peer is
  // reported with what it changed instead.
  bool must_be_exact = false;
  // wfc only: the level and reconstruction wfc::EncodeOptions defaults to.
  bool is_default = false;
  // wfc only: EncodeOptions::keep_order (issue 16's column).
  bool keep_order = false;
  // Measured at this quantization only (0: at every q of the run).
  int only_bits = 0;
  // How the codec is set up, one sentence for RESULTS.md.
  std::string description;
};

// Stored bytes of one encoded mesh, split where the codec lets us say so
// honestly; split == false means only total is known.
struct EncodedSizes {
  uint64_t total = 0;
  bool split = false;
  uint64_t connectivity = 0;
  uint64_t geometry = 0;
  uint64_t corrections = 0;
  uint64_t other = 0;  // headers and framing
  int64_t correction_count = -1;  // wfc: triangles removed + added by the corrections stream
  std::string streams;            // wfc: stored bytes per stream, "vertex:821;edge:1799;..."
  int64_t order_bytes = -1;       // wfc: the order stream's bytes (0 without keep_order)
};

struct Verification {
  bool ok = false;       // wfc: verifyDecoded passed; peer: decoded a mesh at all
  bool unchanged = false;
  std::string message;   // why verification failed, or empty
  MeshChanges changes;
  double max_position_error = 0;
  double grid_step = 0;
  // Whether the decoded mesh has the input's vertex order, face order and
  // first corners (the cells of vertex i and the indices of face k equal the
  // input's): -1 not checked, 0 no, 1 yes.
  int order_kept = -1;
};

// A peer's verdict: what changed from input to decoded, compared as cells
// of grid (peers need not be exact; wfc is checked by wfc::verifyDecoded).
Verification verifyByCells(const wfc::Mesh& input, const wfc::Mesh& decoded, const CellGrid& grid);

class Codec {
 public:
  virtual ~Codec() = default;
  virtual const CodecInfo& info() const = 0;
  // The libraries behind it, with versions, for the report ("Draco 1.5.5").
  virtual std::string libraryVersion() const = 0;
  // Untimed: the input in the codec's own structures at `bits` quantization
  // bits. The mesh outlives every later call until releaseInput.
  virtual wfc::Status setInput(const wfc::Mesh& mesh, int bits) = 0;
  // Timed. out is fresh (empty, no capacity) on every call.
  virtual wfc::Status encode(std::vector<uint8_t>& out) = 0;
  // Untimed: what the stream is made of.
  virtual EncodedSizes sizesOf(const std::vector<uint8_t>& bytes) const = 0;
  // Timed: decode into the codec's own output, kept until releaseDecoded.
  virtual wfc::Status decode(const std::vector<uint8_t>& bytes) = 0;
  // Untimed: the last decode against the input.
  virtual Verification verify() const = 0;
  virtual void releaseDecoded() = 0;
  virtual void releaseInput() = 0;
};

// The codecs of one benchmark run, in measuring order.
struct CodecSetOptions {
  std::vector<int> wfc_levels = {0, 7, 10};
  std::vector<int> draco_levels = {0, 7, 10};
  int meshopt_zstd_level = 19;
  int naive_zstd_level = 19;
};

std::vector<std::unique_ptr<Codec>> makeWfcCodecs(const std::vector<int>& levels);
// wfc with keep_order at `level` (propagate), measured at q `bits` only.
std::unique_ptr<Codec> makeWfcKeepOrderCodec(int level, int bits);
std::unique_ptr<Codec> makeDracoCodec(int compression_level);
std::unique_ptr<Codec> makeMeshoptCodec(int zstd_level);  // null without meshoptimizer
std::unique_ptr<Codec> makeNaiveCodec(int zstd_level);

}  // namespace wfc_bench
