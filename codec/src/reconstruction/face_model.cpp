#include "reconstruction/face_model.h"

namespace wfc {

Status listCandidates(uint32_t vertex_count, uint64_t max_candidates, uint64_t max_work, FaceModel& model) {
  model.graph = buildEdgeGraph(vertex_count, model.edges);
  return listThreeCycles(model.graph, model.edges, max_candidates, model.candidates, max_work, &model.edge_share);
}

Status reconstructModel(Reconstruction method, const std::vector<uint32_t>& edge_faces, DecisionSource& decisions,
                        uint64_t max_work, uint64_t max_bytes, FaceModel& model) {
  return reconstructFaces(method, model.graph, model.candidates, model.edge_share, edge_faces, decisions, model.accepted,
                          model.stats, max_work, max_bytes);
}

void canonicalFaces(const std::vector<Candidate>& candidates, const std::vector<uint32_t>& instances,
                    const std::vector<uint8_t>& orientation, const Corrections& corrections,
                    std::vector<uint32_t>& triangles) {
  triangles.resize(3 * (instances.size() + corrections.explicit_faces.size()));
  uint32_t* out = triangles.data();
  for (size_t i = 0; i < instances.size(); ++i, out += 3) {
    const Candidate& c = candidates[instances[i]];
    // Orientation 1 swaps the last two corners (format-spec 8).
    out[0] = c.v[0];
    out[1] = orientation[i] ? c.v[2] : c.v[1];
    out[2] = orientation[i] ? c.v[1] : c.v[2];
  }
  for (const CornerTriple& t : corrections.explicit_faces) {
    for (int j = 0; j < 3; ++j) out[j] = t[j];
    out += 3;
  }
}

}  // namespace wfc
