// The hint stream (format-spec 12, streams/hint_stream.h): edge face counts
// and decision bits read back as written, and the reader's bounds.
#include <gtest/gtest.h>

#include <vector>

#include "streams/hint_stream.h"
#include "common/ascending_list.h"
#include "common/rans_coder.h"

namespace {

using wfc::Error;
using wfc::Hints;

TEST(HintStream, roundtripKeepsEdgeFaceCountsAndDecisions) {
  Hints hints;
  hints.edge_face_counts = {{3, 1}, {4, 3}, {90, 7}};
  hints.decisions = {1, 0, 0, 1, 1, 1, 0, 1, 0, 1};
  std::vector<uint8_t> bytes;
  wfc::writeHints(hints, bytes);
  Hints back;
  ASSERT_TRUE(wfc::readHints(bytes.data(), bytes.size(), 100, 50, back).ok());
  ASSERT_EQ(back.edge_face_counts.size(), 3u);
  for (size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(back.edge_face_counts[k].edge, hints.edge_face_counts[k].edge);
    EXPECT_EQ(back.edge_face_counts[k].faces, hints.edge_face_counts[k].faces);
  }
  EXPECT_EQ(back.decisions, hints.decisions);
}

// A stream the writer writes for these hints, whatever the rules say.
std::vector<uint8_t> written(std::vector<wfc::EdgeFaceCount> listed, std::vector<uint8_t> decisions) {
  Hints h;
  h.edge_face_counts = std::move(listed);
  h.decisions = std::move(decisions);
  std::vector<uint8_t> bytes;
  wfc::writeHints(h, bytes);
  return bytes;
}

TEST(HintStream, noHintIsAnEmptyStream) {
  std::vector<uint8_t> bytes = {1};
  wfc::writeHints(Hints{}, bytes);
  EXPECT_TRUE(bytes.empty());
  Hints back;
  wfc::RansEncoder e;
  wfc::AscendingListModels listed;
  wfc::GammaModel decision_count;
  wfc::encodeAscending(e, listed, {}, true);
  wfc::encodeGamma(e, decision_count, 0);
  std::vector<uint8_t> zeros;
  e.finish(zeros);
  EXPECT_EQ(wfc::readHints(zeros.data(), zeros.size(), 10, 10, back).code, Error::kCorruptStream);
}

TEST(HintStream, decodeRejectsMoreDecisionsThanCandidatesAndEdgesOutOfRange) {
  Hints back;
  const std::vector<uint8_t> nine = written({}, {1, 1, 1, 1, 1, 1, 1, 1, 1});
  EXPECT_EQ(wfc::readHints(nine.data(), nine.size(), 10, 8, back).code, Error::kCorruptStream);
  EXPECT_EQ(wfc::readHints(nine.data(), nine.size(), 10, 9, back).code, Error::kOk);
  const std::vector<uint8_t> edge = written({{10, 1}}, {});  // listed edge 10 of 10
  EXPECT_EQ(wfc::readHints(edge.data(), edge.size(), 10, 8, back).code, Error::kCorruptStream);
  const std::vector<uint8_t> count = written({{3, 0}}, {});  // the code 2^32 - 2: a count past 2^32 - 1
  EXPECT_EQ(wfc::readHints(count.data(), count.size(), 10, 8, back).code, Error::kCorruptStream);
  std::vector<uint8_t> trailing = written({{3, 1}}, {0});
  trailing.insert(trailing.end(), {0, 0});
  EXPECT_EQ(wfc::readHints(trailing.data(), trailing.size(), 10, 8, back).code, Error::kCorruptStream);
}

TEST(HintStream, edgeFaceNeedsAreTwoUnlessListed) {
  EXPECT_TRUE(wfc::edgeFaceNeeds(5, {}).empty());
  EXPECT_EQ(wfc::edgeFaceNeeds(5, {{1, 1}, {3, 4}}), (std::vector<uint32_t>{2, 1, 2, 4, 2}));
}

}  // namespace
