// The hint stream (format-spec 12, streams/hint_stream.h): edge face counts
// and decision bits read back as written, and the reader's bounds.
#include <gtest/gtest.h>

#include <vector>

#include "streams/hint_stream.h"
#include "support/varints.h"

namespace {

using wfc_test::varints;
using wfc::Error;
using wfc::Hints;

TEST(HintStream, roundtripKeepsEdgeFaceCountsAndDecisions) {
  Hints hints;
  hints.edge_face_counts = {{3, 1}, {4, 3}, {90, 7}};
  hints.decisions = {1, 0, 0, 1, 1, 1, 0, 1, 0, 1};  // ten bits: two bytes, six padding bits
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

TEST(HintStream, noHintIsAnEmptyStream) {
  std::vector<uint8_t> bytes = {1};
  wfc::writeHints(Hints{}, bytes);
  EXPECT_TRUE(bytes.empty());
  Hints back;
  const std::vector<uint8_t> zeros = varints({0, 0});
  EXPECT_EQ(wfc::readHints(zeros.data(), zeros.size(), 10, 10, back).code, Error::kCorruptStream);
}

TEST(HintStream, decodeRejectsSetPaddingBits) {
  std::vector<uint8_t> bytes = varints({0, 3});
  bytes.push_back(0x0f);  // bit 3 is padding after three decisions
  Hints back;
  EXPECT_EQ(wfc::readHints(bytes.data(), bytes.size(), 10, 10, back).code, Error::kReservedBitsSet);
}

TEST(HintStream, decodeRejectsMoreDecisionsThanCandidatesAndEdgesOutOfRange) {
  Hints back;
  std::vector<uint8_t> bytes = varints({0, 9});
  bytes.insert(bytes.end(), {0xff, 0x01});
  EXPECT_EQ(wfc::readHints(bytes.data(), bytes.size(), 10, 8, back).code, Error::kCorruptStream);
  const std::vector<uint8_t> edge = varints({1, 10, 0, 0});  // listed edge 10 of 10
  EXPECT_EQ(wfc::readHints(edge.data(), edge.size(), 10, 8, back).code, Error::kCorruptStream);
  std::vector<uint8_t> short_bits = varints({0, 9});  // nine decisions need two bytes
  short_bits.push_back(0xff);
  EXPECT_EQ(wfc::readHints(short_bits.data(), short_bits.size(), 10, 16, back).code, Error::kCorruptStream);
}

TEST(HintStream, edgeFaceNeedsAreTwoUnlessListed) {
  EXPECT_TRUE(wfc::edgeFaceNeeds(5, {}).empty());
  EXPECT_EQ(wfc::edgeFaceNeeds(5, {{1, 1}, {3, 4}}), (std::vector<uint32_t>{2, 1, 2, 4, 2}));
}

}  // namespace
