// The vertex stream of format versions 1 and 2 (format-spec 9.1), and the
// float positions of every version (9.2): positions in canonical order.
#pragma once

#include <cstdint>
#include <vector>

#include "wfc/wfc.h"

namespace wfc {

// Quantized: per vertex, x y z as zigzag varints of the difference to the
// previous vertex's cell (the first vertex against 0).
void writeQuantizedVertices(const std::vector<int32_t>& cells, std::vector<uint8_t>& out);
// min_cell/max_cell: the range every cell must lie in.
Status readQuantizedVertices(const uint8_t* data, size_t size, uint32_t vertex_count, int64_t min_cell,
                             int64_t max_cell, std::vector<int32_t>& cells);

// Lossless: the float32 bits of x, y, z per vertex, little-endian.
void writeFloatVertices(const std::vector<float>& positions, std::vector<uint8_t>& out);
// Rejects NaN and infinite values: no encoder writes them.
Status readFloatVertices(const uint8_t* data, size_t size, uint32_t vertex_count, std::vector<float>& positions);

}  // namespace wfc
