// The order in which the vertex stream may predict the vertices
// (format-spec 9.1.2): a prediction-degree traversal over the decoded faces.
// The next vertex is always one with the most faces whose two other
// vertices are already predicted (counted up to 3), so most vertices are
// predicted from two or more parallelograms instead of the one or two the
// breadth-first vertex order leaves them (about 3% fewer vertex-stream bits
// on the corpus, 6-7% on large scanned meshes; see bench/COMPRESSION.md).
// The vertex ids do not change: only the order in which positions are coded.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>
#include "common/ids.h"

namespace wfc {

// edges: the edge list (a, b), a < b, by b then a, unique, ids < vertex_count.
// face_offsets (edge_count + 1 entries) and apex: per edge id, the third
// vertex of each face on it, in face-list order. Returns the vertices in
// prediction order, each once. Work and memory O(V + E + faces on edges).
std::vector<uint32_t> predictionOrder(uint32_t vertex_count, const EdgeList& edges,
                                      const std::vector<uint32_t>& face_offsets, const std::vector<uint32_t>& apex);

}  // namespace wfc
