// The edge stream (format-spec section 10): the edge graph coded along its
// breadth-first traversal (prepare/traversal_order.h).
//
// The decoder creates vertices in index order. A focus pointer walks the
// vertices; each focus f reads its number of new neighbours (children),
// which become the next vertices. A child v's earlier neighbours all lie in
// [f, v-1] (vertices before the focus have all their neighbours already),
// and in a triangulated surface they are the parent f, a run v-1, v-2, ...
// (the previous child and the front before it) and a run f+1, f+2, ...
// (the front after the focus). So the stream says, per child, the two run
// lengths and, rarely, a few extra neighbours. When the focus catches up
// with the vertices created, the next vertex starts a new component.
// Every symbol is a truncated unary or gamma code under the range coder
// (common/rans_coder.h), with models chosen by what the decoder already knows.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "common/ids.h"
#include "wfc/wfc.h"

namespace wfc {

// edges: the edge list ((a, b), a < b, by b then a, unique) over vertices numbered in
// a traversal order (traversalOrder). kInvalidArgument when the numbering is
// not a breadth-first order the decoder can follow.
Status writeFrontEdges(uint32_t vertex_count, const EdgeList& edges,
                       std::vector<uint8_t>& out);

// Fills edges in the edge list's order. kCorruptStream on anything an encoder
// cannot write: counts beyond the vertices left, more edges than edge_count,
// truncated or padded bytes.
Status readFrontEdges(const uint8_t* data, size_t size, uint32_t vertex_count, uint32_t edge_count,
                      EdgeList& edges);

}  // namespace wfc
