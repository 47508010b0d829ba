#include "reconstruction.h"

namespace wfc {

void reconstructFaces(Reconstruction method, const EdgeGraph& graph, const std::vector<Candidate>& candidates,
                      DecisionSource& decisions, std::vector<uint8_t>& accepted, ReconstructionStats& stats) {
  stats = ReconstructionStats{};
  switch (method) {
    case Reconstruction::kPaper:
      reconstructPaper(candidates, graph.edge_count, accepted, stats);
      return;
    case Reconstruction::kPropagate:
      reconstructPropagate(graph, candidates, decisions, accepted, stats);
      return;
  }
}

}  // namespace wfc
