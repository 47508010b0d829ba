#include "reconstruction.h"

namespace wfc {

void reconstructFaces(Reconstruction method, const EdgeGraph& graph, const std::vector<Candidate>& candidates,
                      const std::vector<uint32_t>& edge_faces, DecisionSource& decisions,
                      std::vector<uint8_t>& accepted, ReconstructionStats& stats) {
  stats = ReconstructionStats{};
  switch (method) {
    case Reconstruction::kPaper:
      reconstructPaper(candidates, graph.edge_count, accepted, stats);
      return;
    case Reconstruction::kPropagate:
      reconstructPropagate(graph, candidates, edge_faces, decisions, accepted, stats);
      return;
  }
}

}  // namespace wfc
