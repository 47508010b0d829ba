#include "reconstruction/reconstruction.h"

namespace wfc {

Status reconstructFaces(Reconstruction method, const EdgeGraph& graph, const std::vector<Candidate>& candidates,
                        const std::vector<uint32_t>& edge_share, const std::vector<uint32_t>& edge_faces,
                        DecisionSource& decisions, std::vector<uint8_t>& accepted, ReconstructionStats& stats, uint64_t max_work,
                        uint64_t max_bytes) {
  stats = ReconstructionStats{};
  // Both reconstructions start from the candidates per edge, which the
  // listing counts (listThreeCycles); counted here only when it was not
  // asked to.
  std::vector<uint32_t> counted;
  if (edge_share.size() != graph.edge_count) {
    counted.assign(graph.edge_count, 0);
    for (const Candidate& c : candidates)
      for (uint32_t e : c.e) ++counted[e];
  }
  const std::vector<uint32_t>& share = counted.empty() ? edge_share : counted;
  switch (method) {
    case Reconstruction::kPaper:
      reconstructPaper(candidates, share, accepted, stats);  // linear: a fixed number of passes
      return Status::success();
    case Reconstruction::kPropagate:
      return reconstructPropagate(graph, candidates, share, edge_faces, decisions, accepted, max_work, max_bytes);
  }
  return Status::failure(Error::kInvalidArgument, "unknown reconstruction");
}

}  // namespace wfc
