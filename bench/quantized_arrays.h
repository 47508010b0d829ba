// What the meshopt peer and the naive baseline share: positions quantized on
// wfc's grid (so their cells are wfc's cells), a small header that makes the
// stream self-contained, and zstd frames.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "cell_grid.h"
#include "codec.h"
#include "wfc/wfc.h"

namespace wfc_bench {

// Everything a decoder needs besides the frames: counts, the grid, and where
// the first frame ends. Counted as "other" bytes.
struct QuantizedHeader {
  uint32_t vertex_count = 0;
  uint32_t triangle_count = 0;
  float origin[3] = {0, 0, 0};
  double step = 1;
  uint8_t bits = 0;
  uint32_t first_frame_bytes = 0;
};
constexpr size_t kQuantizedHeaderBytes = 4 + 4 + 12 + 8 + 4 + 4;

QuantizedHeader headerFor(const wfc::Mesh& mesh, const CellGrid& grid);
void appendHeader(const QuantizedHeader& header, std::vector<uint8_t>& out);
bool readHeader(const std::vector<uint8_t>& bytes, QuantizedHeader& header);

// Bytes per stored cell: 2 up to 16 bits, else 4.
int cellBytes(int bits);

// Cells of every vertex, `components` per vertex (3, or 4 with a zero pad so
// that a meshopt vertex is a multiple of 4 bytes), cellBytes(bits) each.
void quantizeVertices(const wfc::Mesh& mesh, const CellGrid& grid, int components, std::vector<uint8_t>& out);

// Back to float32 the way wfc dequantizes: float(double(origin) + cell * step).
void dequantizeVertices(const uint8_t* cells, size_t vertex_count, int components, const QuantizedHeader& header,
                        std::vector<float>& positions);

// Appends one zstd frame of data; returns its size, 0 on error.
size_t appendZstdFrame(const void* data, size_t size, int level, std::vector<uint8_t>& out, std::string& error);

// The layout both zstd baselines write: header, then two zstd frames (first
// and second buffer), first_frame_bytes patched into the header. Replaces out.
bool writeTwoFrames(QuantizedHeader header, const void* first, size_t first_size, const void* second,
                    size_t second_size, int level, std::vector<uint8_t>& out, std::string& error);

// The sizes of a writeTwoFrames stream: the header is "other", the first
// frame connectivity or geometry as first_is_geometry says, the second the
// rest. Unsplit (total only) when the header does not read.
EncodedSizes twoFrameSizes(const std::vector<uint8_t>& bytes, bool first_is_geometry);

// Decompresses the single frame [p, p + n) into out (resized to its content
// size); false with a message on any error.
bool decompressZstdFrame(const uint8_t* p, size_t n, std::vector<uint8_t>& out, std::string& error);
// Same, straight into dst, whose size the frame's content must match.
bool decompressZstdFrameInto(const uint8_t* p, size_t n, void* dst, size_t dst_size, std::string& error);

}  // namespace wfc_bench
