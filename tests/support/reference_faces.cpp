#include "support/reference_faces.h"

#include <algorithm>

namespace wfc_test {

ReferenceFaces referenceFaces(const std::vector<uint32_t>& triangles, const wfc::EdgeList& edges) {
  ReferenceFaces faces;
  auto edgeId = [&](uint32_t a, uint32_t b, uint32_t& id) {
    const wfc::Edge key(std::min(a, b), std::max(a, b));
    const auto it = std::lower_bound(edges.begin(), edges.end(), key, wfc::edgeOrderLess);
    id = uint32_t(it - edges.begin());
    return it != edges.end() && *it == key;
  };
  for (size_t f = 0; f + 2 < triangles.size(); f += 3) {
    wfc::Candidate c;
    for (int i = 0; i < 3; ++i) c.v[i] = triangles[f + i];
    if (c.v[0] == c.v[1] || c.v[1] == c.v[2] || c.v[0] == c.v[2]) continue;
    bool usable = true;
    for (int i = 0; i < 3; ++i) usable = usable && edgeId(c.v[i], c.v[(i + 1) % 3], c.e[i]);
    if (!usable) continue;
    faces.instances.push_back(uint32_t(faces.candidates.size()));
    faces.candidates.push_back(c);
  }
  return faces;
}

}  // namespace wfc_test
