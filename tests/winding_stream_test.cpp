// The winding stream (format-spec 8.2, streams/winding_stream.h) and the
// orientation solver that writes and applies it (8.1,
// reconstruction/orientation.h).
#include <gtest/gtest.h>

#include <vector>

#include "reconstruction/candidate_listing.h"
#include "reconstruction/orientation.h"
#include "streams/winding_stream.h"
#include "common/ascending_list.h"
#include "common/rans_coder.h"

namespace {

using wfc::Candidate;
using wfc::Error;
using wfc::WindingHints;

TEST(WindingStream, roundtripKeepsTwistedEdgesAndFlippedComponents) {
  WindingHints hints;
  hints.twisted_edges = {0, 7, 8, 100};
  hints.flipped_components = {1, 3};
  std::vector<uint8_t> bytes;
  wfc::writeWinding(hints, bytes);
  WindingHints back;
  ASSERT_TRUE(wfc::readWinding(bytes.data(), bytes.size(), 101, 4, back).ok());
  EXPECT_EQ(back.twisted_edges, hints.twisted_edges);
  EXPECT_EQ(back.flipped_components, hints.flipped_components);
}

// A stream the writer writes for these lists, whatever the rules say.
std::vector<uint8_t> written(std::vector<uint32_t> twisted, std::vector<uint32_t> flipped) {
  WindingHints w;
  w.twisted_edges = std::move(twisted);
  w.flipped_components = std::move(flipped);
  std::vector<uint8_t> bytes;
  wfc::writeWinding(w, bytes);
  return bytes;
}

TEST(WindingStream, nothingToSayIsAnEmptyStream) {
  std::vector<uint8_t> bytes = {9};
  wfc::writeWinding(WindingHints{}, bytes);
  EXPECT_TRUE(bytes.empty());
  WindingHints back;
  EXPECT_EQ(wfc::readWinding(nullptr, 0, 10, 10, back).code, Error::kOk);
  wfc::RansEncoder e;
  wfc::AscendingListModels twisted, flipped;
  wfc::encodeAscending(e, twisted, {}, true);
  wfc::encodeAscending(e, flipped, {}, true);
  std::vector<uint8_t> zeros;
  e.finish(zeros);
  EXPECT_EQ(wfc::readWinding(zeros.data(), zeros.size(), 10, 10, back).code, Error::kCorruptStream);
}

TEST(WindingStream, decodeRejectsEntriesOutOfRange) {
  WindingHints back;
  const std::vector<uint8_t> edge = written({10}, {});  // twisted edge 10 of 10
  EXPECT_EQ(wfc::readWinding(edge.data(), edge.size(), 10, 10, back).code, Error::kCorruptStream);
  const std::vector<uint8_t> component = written({}, {3, 4});  // components 3, 4 of 4
  EXPECT_EQ(wfc::readWinding(component.data(), component.size(), 10, 4, back).code, Error::kCorruptStream);
  std::vector<uint8_t> trailing = written({2}, {});
  trailing.insert(trailing.end(), {0, 0});
  EXPECT_EQ(wfc::readWinding(trailing.data(), trailing.size(), 10, 4, back).code, Error::kCorruptStream);
}

// Two triangles on the edge (1, 2), as the listing gives them
// (v0 < v1 < v2; e[0] = {v0,v1}, e[1] = {v1,v2}, e[2] = {v0,v2}), over the
// edge list (0,1) (0,2) (1,2) (1,3) (2,3): ids 0..4.
const std::vector<Candidate> kTwoTriangles = {{{0, 1, 2}, {0, 4 - 2, 1}}, {{1, 2, 3}, {2, 4, 3}}};

TEST(Orientation, aConsistentlyWoundPairNeedsNoTwistedEdge) {
  // (0 1 2) and (2 1 3) run the shared edge 1-2 in opposite directions.
  const std::vector<uint32_t> instances = {0, 1};
  for (uint8_t first : {0, 1}) {
    const std::vector<uint8_t> orientation = {first, uint8_t(1 - first)};
    const WindingHints hints = wfc::windingHints(kTwoTriangles, instances, 5, orientation);
    EXPECT_TRUE(hints.twisted_edges.empty());
    EXPECT_EQ(hints.flipped_components.size(), size_t(first));
    std::vector<uint8_t> back;
    ASSERT_TRUE(wfc::applyWinding(kTwoTriangles, instances, 5, hints, back).ok());
    EXPECT_EQ(back, orientation);
  }
}

TEST(Orientation, anInconsistentPairListsItsSharedEdge) {
  const std::vector<uint32_t> instances = {0, 1};
  const std::vector<uint8_t> orientation = {0, 0};  // (0 1 2) and (1 2 3): both run 1 -> 2
  const WindingHints hints = wfc::windingHints(kTwoTriangles, instances, 5, orientation);
  EXPECT_EQ(hints.twisted_edges, (std::vector<uint32_t>{2}));
  std::vector<uint8_t> back;
  ASSERT_TRUE(wfc::applyWinding(kTwoTriangles, instances, 5, hints, back).ok());
  EXPECT_EQ(back, orientation);
}

TEST(Orientation, applyRejectsATwistedEdgeThatIsNotManifold) {
  WindingHints hints;
  hints.twisted_edges = {0};  // edge 0-1 has one face
  std::vector<uint8_t> back;
  EXPECT_EQ(wfc::applyWinding(kTwoTriangles, {0, 1}, 5, hints, back).code, Error::kCorruptStream);
}

}  // namespace
