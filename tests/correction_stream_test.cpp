// The correction stream (format-spec 7.1, streams/correction_stream.h):
// what the writer writes reads back as written, an empty correction list is
// an empty stream, and the reader enforces every rule of 7.1 against the
// reconstruction's result.
#include <gtest/gtest.h>

#include <vector>

#include "reconstruction/corrections.h"
#include "streams/correction_stream.h"
#include "common/ascending_list.h"
#include "common/rans_coder.h"

namespace {

using wfc::Corrections;
using wfc::Error;

// Six candidates, of which 0, 2 and 5 were accepted by the reconstruction.
const std::vector<uint8_t> kAccepted = {1, 0, 1, 0, 0, 1};
constexpr uint32_t kVertices = 10;
constexpr uint64_t kTriangles = 20;

wfc::Status read(const std::vector<uint8_t>& bytes, Corrections& out) {
  return wfc::readCorrections(bytes.data(), bytes.size(), kAccepted, kVertices, kTriangles, out);
}

// A stream the writer writes for these lists, whatever the rules say: the
// reader is the one that checks.
std::vector<uint8_t> written(std::vector<uint32_t> removed, std::vector<uint32_t> added,
                             std::vector<wfc::CornerTriple> explicit_faces) {
  Corrections c;
  c.removed = std::move(removed);
  c.added = std::move(added);
  c.explicit_faces = std::move(explicit_faces);
  std::vector<uint8_t> bytes;
  wfc::writeCorrections(c, bytes);
  return bytes;
}

TEST(CorrectionStream, roundtripKeepsRemovedAddedAndExplicitFaces) {
  Corrections c;
  c.removed = {0, 5};
  c.added = {1, 1, 4};  // a repeat adds a duplicate face
  c.explicit_faces = {{2, 2, 7}, {3, 3, 9}};  // each in its smallest rotation, sorted
  std::vector<uint8_t> bytes;
  wfc::writeCorrections(c, bytes);
  Corrections back;
  ASSERT_TRUE(read(bytes, back).ok());
  EXPECT_EQ(back.removed, c.removed);
  EXPECT_EQ(back.added, c.added);
  EXPECT_EQ(back.explicit_faces, c.explicit_faces);
}

TEST(CorrectionStream, noCorrectionIsAnEmptyStream) {
  std::vector<uint8_t> bytes = {1, 2, 3};
  wfc::writeCorrections(Corrections{}, bytes);
  EXPECT_TRUE(bytes.empty());
  Corrections back;
  EXPECT_TRUE(read(bytes, back).ok());
  EXPECT_EQ(back.count(), 0u);
  // Three zero counts are not how "nothing" is said.
  wfc::RansEncoder e;
  wfc::AscendingListModels removed, added;
  wfc::GammaModel explicit_count;
  wfc::encodeAscending(e, removed, {}, true);
  wfc::encodeAscending(e, added, {}, false);
  wfc::encodeGamma(e, explicit_count, 0);
  std::vector<uint8_t> zeros;
  e.finish(zeros);
  EXPECT_EQ(read(zeros, back).code, Error::kCorruptStream);
}

TEST(CorrectionStream, decodeRejectsRemovingACandidateThatWasNotAccepted) {
  Corrections back;
  const wfc::Status st = read(written({1}, {}, {}), back);  // remove candidate 1
  EXPECT_EQ(st.code, Error::kCorruptStream);
  EXPECT_NE(st.message.find("is not a reconstructed face"), std::string::npos) << st.message;
  EXPECT_EQ(back.count(), 0u);
}

TEST(CorrectionStream, decodeRejectsACandidateBothRemovedAndAdded) {
  Corrections back;
  EXPECT_EQ(read(written({2}, {2}, {}), back).code, Error::kCorruptStream);
}

TEST(CorrectionStream, decodeRejectsIndicesBeyondTheCandidates) {
  Corrections back;
  EXPECT_EQ(read(written({}, {6}, {}), back).code, Error::kCorruptStream);      // added 6 of 6
  EXPECT_EQ(read(written({0, 6}, {}, {}), back).code, Error::kCorruptStream);   // removed 0, then 6
}

TEST(CorrectionStream, decodeRejectsExplicitFacesThatBreakTheRules) {
  Corrections back;
  // Three distinct vertices: that face is a candidate, not an explicit face.
  EXPECT_EQ(read(written({}, {}, {{1, 2, 3}}), back).code, Error::kCorruptStream);
  // Not in its smallest rotation: (1, 2, 1) is (1, 1, 2) rotated.
  EXPECT_EQ(read(written({}, {}, {{1, 2, 1}}), back).code, Error::kCorruptStream);
  // Not sorted.
  EXPECT_EQ(read(written({}, {}, {{3, 3, 4}, {3, 3, 3}}), back).code, Error::kCorruptStream);
  // A vertex beyond the mesh.
  EXPECT_EQ(read(written({}, {}, {{1, 1, kVertices}}), back).code, Error::kCorruptStream);
}

TEST(CorrectionStream, decodeRejectsEveryTruncationAndATrailingByte) {
  Corrections c;
  c.removed = {2};
  c.added = {3};
  c.explicit_faces = {{4, 4, 5}};
  std::vector<uint8_t> bytes;
  wfc::writeCorrections(c, bytes);
  Corrections back;
  for (size_t n = 1; n < bytes.size(); ++n)
    EXPECT_NE(read(std::vector<uint8_t>(bytes.begin(), bytes.begin() + long(n)), back).code, Error::kOk) << n;
  bytes.insert(bytes.end(), {0, 0});
  EXPECT_EQ(read(bytes, back).code, Error::kCorruptStream);
}

TEST(CorrectionStream, countsAreBoundedByWhatTheyCount) {
  // More removed than candidates, more added or explicit than triangles.
  Corrections back;
  std::vector<uint32_t> many(7);
  for (uint32_t i = 0; i < 7; ++i) many[i] = i % 6;
  EXPECT_EQ(read(written({0, 1, 2, 3, 4, 5, 6}, {}, {}), back).code, Error::kCorruptStream);
  std::vector<uint32_t> added(kTriangles + 1, 1);
  EXPECT_EQ(read(written({}, added, {}), back).code, Error::kCorruptStream);
}

TEST(Corrections, computeAndApplyGiveTheWantedFaceMultiset) {
  // want: candidate 0 once (accepted, kept), 2 not at all (accepted: removed),
  // 3 twice (not accepted: added twice), 5 twice (accepted: added once).
  const std::vector<uint32_t> want = {1, 0, 0, 2, 0, 2};
  const Corrections c = wfc::computeCorrections(kAccepted, want, {{3, 3, 1}, {1, 2, 1}});
  EXPECT_EQ(c.removed, (std::vector<uint32_t>{2}));
  EXPECT_EQ(c.added, (std::vector<uint32_t>{3, 3, 5}));
  EXPECT_EQ(c.explicit_faces, (std::vector<wfc::CornerTriple>{{1, 2, 1}, {3, 3, 1}}));  // sorted
  EXPECT_EQ(wfc::faceInstances(kAccepted, c), (std::vector<uint32_t>{0, 3, 3, 5, 5}));
}

}  // namespace
