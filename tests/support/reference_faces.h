// The faces the vertex stream predicts over, from a plain triangle list: the
// tests' and tools' stand-in for the decoder's face instances (format-spec
// 9.3.1), so that a vertex stream can be written or read for any faces and
// edges, not only those a reconstruction lists.
#pragma once

#include <cstdint>
#include <vector>

#include "common/ids.h"
#include "reconstruction/candidate_listing.h"

namespace wfc_test {

struct ReferenceFaces {
  std::vector<wfc::Candidate> candidates;
  std::vector<uint32_t> instances;  // 0, 1, 2, ...: every candidate once, in list order
};

// Each face with three distinct vertices whose three edges are in edges
// (sorted unique (a, b), a < b), in list order, its corners as given and its
// edge ids found by search (e[i] the edge (v[i], v[i+1])). Other faces are
// left out, as the decoder's instances never hold them.
ReferenceFaces referenceFaces(const std::vector<uint32_t>& triangles, const wfc::EdgeList& edges);

}  // namespace wfc_test
