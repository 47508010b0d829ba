// The edge stream of format versions 1 and 2 (format-spec 10.1; versions 3 and 4
// use edge_front_codec.h): the undirected edge set, per
// vertex a in canonical order, the neighbours b > a ascending. Decode only:
// the encoder writes version 4.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "wfc/wfc.h"

namespace wfc {

Status readEdges(const uint8_t* data, size_t size, uint32_t vertex_count, uint32_t edge_count,
                 std::vector<std::pair<uint32_t, uint32_t>>& edges);

}  // namespace wfc
