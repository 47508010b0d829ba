// The order stream (format-spec section 11), present only with KEEP_ORDER:
// how to go from the canonical mesh back to the input's vertex order, face
// order and first corners.
//
// Real orders have structure (a grid in row-major order, a scan in scan
// order, an exporter's traversal), so the stream codes each order against
// what the decoder already knows -- the canonical mesh, its edges and
// positions -- rather than as a permutation: the input's next vertex is
// most often the canonical successor of the previous one, a neighbour of it
// (the one nearest to where the previous step points), or a neighbour of
// the oldest vertex that still has unplaced neighbours; the next face most
// often shares an edge with the previous one or touches the oldest vertex
// with faces left. Only the rest is coded as a rank among what is left.
#pragma once

#include <cstdint>
#include <vector>

#include "common/ids.h"
#include "wfc/wfc.h"

namespace wfc {

// What the decoder knows when it reads the order stream: the canonical mesh
// (format-spec 5) and the edge list (6.1).
struct CanonicalMesh {
  uint32_t vertex_count = 0;
  const float* positions = nullptr;    // 3 per vertex, canonical order
  const uint32_t* triangles = nullptr; // 3 per face, canonical order and first corners
  uint64_t face_count = 0;
  const EdgeList* edges = nullptr;
};

// vertex_of_canonical[i]: input index of canonical vertex i (a permutation).
// face_codes[k] = 3 * canonical face index + rotation, for input face k (a
// permutation of the canonical faces; input face k is the canonical face's
// corners from corner `rotation` on).
void writeOrder(const CanonicalMesh& mesh, const std::vector<uint32_t>& vertex_of_canonical,
                const std::vector<uint64_t>& face_codes, std::vector<uint8_t>& out);
Status readOrder(const uint8_t* data, size_t size, const CanonicalMesh& mesh,
                 std::vector<uint32_t>& vertex_of_canonical, std::vector<uint64_t>& face_codes);

}  // namespace wfc
