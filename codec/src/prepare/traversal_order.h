// The canonical vertex order (format-spec 5.1): a
// breadth-first traversal of the edge graph whose children of each focus
// vertex follow the fan around it, so that every new vertex's earlier
// neighbours sit next to the parent and to the last vertex created (what
// the edge stream of section 10 codes in a few bits). Only the encoder
// runs it: the decoder reads the order off the edge stream.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>
#include "common/ids.h"

namespace wfc {

// vertex_count vertices ranked 0..n-1 (Morton rank: lower ranks win ties),
// edges (a, b), a < b, sorted and unique. Returns order[t] = the rank of the
// vertex that comes t-th. Components start at their lowest-ranked vertex;
// within a focus, children follow the walk from the last created vertex
// along the focus's neighbours, ties and new walks by rank. Linear in the
// graph size (each adjacency list is walked a bounded number of times).
std::vector<uint32_t> traversalOrder(uint32_t vertex_count, const EdgeList& edges);

}  // namespace wfc
