// The attribute streams (format-spec 16): one per vertex attribute, after
// the six streams, each under the coding its descriptor names. The decoder
// reads them last: the grid and integer codings predict along the decoded
// faces like the positions (16.3), the octahedral coding predicts each
// normal from the decoded faces and positions around its vertex (16.4).
#pragma once

#include <cstdint>
#include <vector>

#include "container/container.h"
#include "reconstruction/candidate_listing.h"
#include "streams/vertex_stream.h"
#include "wfc/wfc.h"

namespace wfc {

// What both sides know when an attribute stream is coded: the canonical
// mesh (vertex and face order of format-spec 5), its face instances (7.2)
// and edges (6.1), and the decoded positions.
struct AttributeContext {
  uint32_t vertex_count = 0;
  PredictorFaces faces;  // the face instances with their edge ids
  const EdgeList* edges = nullptr;
  const float* positions = nullptr;    // decoded, canonical order
  const uint32_t* triangles = nullptr; // canonical faces and corners
  uint64_t triangle_count = 0;
};

// vertex_of_canonical: the input vertex of each canonical vertex.
// try_snapping: the grid and integer codings may try snapping (9.1.6).
void writeAttributeStream(const VertexAttribute& attribute, const AttributeHeader& coding,
                          const std::vector<uint32_t>& vertex_of_canonical, const AttributeContext& context,
                          bool try_snapping, std::vector<uint8_t>& out);

// The attribute of coding.stream, in canonical vertex order.
Status readAttributeStream(const AttributeHeader& coding, const AttributeContext& context, VertexAttribute& out);

}  // namespace wfc
