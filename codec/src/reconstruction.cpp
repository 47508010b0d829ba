#include "reconstruction.h"

namespace wfc {

void reconstructFaces(Reconstruction method, const std::vector<Candidate>& candidates, uint32_t edge_count,
                      std::vector<uint8_t>& accepted, ReconstructionStats& stats) {
  stats = ReconstructionStats{};
  switch (method) {
    case Reconstruction::kPaper:
      reconstructPaper(candidates, edge_count, accepted, stats);
      return;
  }
}

}  // namespace wfc
