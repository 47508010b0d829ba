// Corrections (format-spec section 7): what the encoder tells the decoder so
// that the decoded face multiset equals the input's, whatever the
// reconstruction got wrong, and the face instances they leave. Their bytes
// are streams/correction_stream.h.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "wfc/wfc.h"

namespace wfc {

using CornerTriple = std::array<uint32_t, 3>;

struct Corrections {
  std::vector<uint32_t> removed;  // candidate indices, strictly increasing, each accepted
  std::vector<uint32_t> added;    // candidate indices, non-decreasing (a repeat adds a duplicate face)
  // Faces with a repeated vertex (never 3-cycles), in winding order, each
  // rotated to its smallest rotation, sorted lexicographically.
  std::vector<CornerTriple> explicit_faces;

  uint64_t count() const { return removed.size() + added.size() + explicit_faces.size(); }
};

// want[i] = how many of the mesh's faces have candidate i's vertex set.
Corrections computeCorrections(const std::vector<uint8_t>& accepted, const std::vector<uint32_t>& want,
                               std::vector<CornerTriple> explicit_faces);

// The candidate index of each decoded face with three distinct vertices,
// ascending, repeated for duplicate faces (format-spec 7.2).
std::vector<uint32_t> faceInstances(const std::vector<uint8_t>& accepted, const Corrections& corrections);

}  // namespace wfc
