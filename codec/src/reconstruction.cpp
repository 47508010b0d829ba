#include "reconstruction.h"

namespace wfc {

Status reconstructFaces(Reconstruction method, const EdgeGraph& graph, const std::vector<Candidate>& candidates,
                        const std::vector<uint32_t>& edge_share, const std::vector<uint32_t>& edge_faces,
                        DecisionSource& decisions, std::vector<uint8_t>& accepted, ReconstructionStats& stats, uint64_t max_work) {
  stats = ReconstructionStats{};
  switch (method) {
    case Reconstruction::kPaper:
      reconstructPaper(candidates, graph.edge_count, accepted, stats);  // linear: a fixed number of passes
      return Status::success();
    case Reconstruction::kPropagate:
      return reconstructPropagate(graph, candidates, edge_share, edge_faces, decisions, accepted, stats, max_work);
  }
  return Status::failure(Error::kInvalidArgument, "unknown reconstruction");
}

}  // namespace wfc
