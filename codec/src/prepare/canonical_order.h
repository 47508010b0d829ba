// Canonical vertex and face order (format-spec section 5).
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "common/ids.h"
#include "wfc/wfc.h"

namespace wfc {

// Vertices sorted by the Morton (z-order) interleaving of their three order
// keys (x most significant at each bit), ties by input index. Returns, for
// each position, the input vertex index: the rank that breaks ties in the
// canonical order.
std::vector<uint32_t> mortonVertexOrder(const std::vector<uint32_t>& keys);

// The canonical vertex order (format-spec 5.1): the
// breadth-first traversal of the mesh's edge graph (traversal_order.h), ties
// and component starts by Morton rank. Returns, for each canonical position,
// the input vertex index.
// canonical_edges, if given, receives faceEdges in canonical ids (the
// encoder's edge list), renumbered from the traversal's own edges.
std::vector<uint32_t> canonicalVertexOrder(const Mesh& mesh, const std::vector<uint32_t>& keys,
                                           EdgeList* canonical_edges = nullptr);

// The edges of the faces with three distinct corners, as (a, b), a < b,
// sorted and unique, in the ids id_of_vertex gives (format-spec 6.1).
EdgeList faceEdges(const Mesh& mesh, const std::vector<uint32_t>& id_of_vertex);

// The rotation (0, 1 or 2) of a corner triple that is lexicographically
// smallest; rotate(t, r) = (t[r], t[r+1], t[r+2]).
int smallestRotation(const uint32_t t[3]);

}  // namespace wfc
