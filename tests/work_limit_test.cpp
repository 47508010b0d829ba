// Work limits (format-spec 13): a dense graph cannot make the decoder run
// for hours, and the encoder still represents such meshes (falling back to
// the paper's linear stages).
#include <gtest/gtest.h>

#include <vector>

#include "wfc/verify.h"
#include "wfc/wfc.h"

namespace {

// Every triangle of a k-clique, plus a triangle strip whose edges lift the
// default candidate limit above the clique's C(k,3) 3-cycles.
wfc::Mesh cliqueWithStrip(int k) {
  wfc::Mesh m;
  for (int i = 0; i < k; ++i) m.positions.insert(m.positions.end(), {float(i), float(i * i % 7), float(i % 3)});
  for (int a = 0; a < k; ++a)
    for (int b = a + 1; b < k; ++b)
      for (int c = b + 1; c < k; ++c) m.triangles.insert(m.triangles.end(), {uint32_t(a), uint32_t(b), uint32_t(c)});
  const uint32_t base = uint32_t(k), strip = uint32_t(k * k * k / 12 + 2000);
  for (uint32_t i = 0; i < strip + 2; ++i) m.positions.insert(m.positions.end(), {100.0f + float(i), float(i % 2), 0.0f});
  for (uint32_t i = 0; i < strip; ++i) m.triangles.insert(m.triangles.end(), {base + i, base + i + 1, base + i + 2});
  return m;
}

TEST(WorkLimit, denseCliqueFallsBackToThePaperStagesAndRoundTrips) {
  wfc::Mesh mesh = cliqueWithStrip(40);
  wfc::EncodeOptions options;  // propagate requested
  std::vector<uint8_t> stream;
  ASSERT_TRUE(wfc::encode(mesh, options, stream).ok());
  wfc::StreamInfo info;
  ASSERT_TRUE(wfc::readInfo(stream.data(), stream.size(), info).ok());
  EXPECT_EQ(info.reconstruction, wfc::Reconstruction::kPaper);
  // analyze() (wfc check) reports the reconstruction the stream would use.
  wfc::EncodeReport report;
  ASSERT_TRUE(wfc::analyze(mesh, options, report).ok());
  EXPECT_EQ(report.reconstruction, wfc::Reconstruction::kPaper);
  ASSERT_TRUE(wfc::analyze(cliqueWithStrip(8), options, report).ok());
  EXPECT_EQ(report.reconstruction, wfc::Reconstruction::kPropagate);
  wfc::Mesh decoded;
  ASSERT_TRUE(wfc::decode(stream.data(), stream.size(), wfc::DecodeLimits{}, decoded).ok());
  EXPECT_TRUE(wfc::verifyDecoded(mesh, options, decoded).ok());
}

TEST(WorkLimit, decoderStopsAtTheCallersWorkLimit) {
  wfc::Mesh mesh = cliqueWithStrip(16);
  std::vector<uint8_t> stream;
  ASSERT_TRUE(wfc::encode(mesh, wfc::EncodeOptions{}, stream).ok());
  wfc::DecodeLimits limits;
  limits.max_work = 1000;  // the listing alone takes more
  wfc::Mesh decoded;
  EXPECT_EQ(wfc::decode(stream.data(), stream.size(), limits, decoded).code, wfc::Error::kLimitExceeded);
  EXPECT_EQ(decoded.vertexCount(), 0u);
  limits = wfc::DecodeLimits{};
  EXPECT_TRUE(wfc::decode(stream.data(), stream.size(), limits, decoded).ok());
}

}  // namespace
