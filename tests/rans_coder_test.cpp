// The entropy coder (format-spec 2.4, common/rans_coder.h): whatever mix of
// symbols is encoded decodes back and consumes exactly every byte; the
// decoder notices truncation, padding and a bad initial state; the models'
// frequencies stay valid; golden bytes pin the coder and its models.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "common/rans_coder.h"

namespace {

using wfc::BitModel;
using wfc::GammaModel;
using wfc::RansDecoder;
using wfc::RansEncoder;
using wfc::SymbolModel;

// One run of mixed symbols: adaptive bits, raw bits (narrow and wide),
// gamma codes and adaptive symbols of three alphabets.
struct Mix {
  std::vector<int> kinds;
  std::vector<uint32_t> values;
};

Mix randomMix(std::mt19937& rng, int count) {
  Mix m;
  for (int i = 0; i < count; ++i) {
    const int kind = int(rng() % 5);
    uint32_t v = 0;
    if (kind == 0) v = (rng() % 100) < 90 ? 0 : 1;
    if (kind == 1) v = rng() & 0x7FF;
    if (kind == 2) v = rng();
    if (kind == 3) v = (rng() % 4 == 0) ? rng() % 0xFFFFFFFFu : rng() % 40;
    if (kind == 4) v = (rng() % 3 == 0) ? rng() % 34 : rng() % 4;
    m.kinds.push_back(kind);
    m.values.push_back(v);
  }
  return m;
}

std::vector<uint8_t> encodeMix(const Mix& m) {
  RansEncoder e;
  BitModel bits[4];
  GammaModel gamma;
  SymbolModel symbols(34);
  for (size_t i = 0; i < m.kinds.size(); ++i) {
    const uint32_t v = m.values[i];
    switch (m.kinds[i]) {
      case 0: bits[i % 4].encode(e, v); break;
      case 1: e.putBits(v, 11); break;
      case 2: e.putWideBits(v, 32); break;
      case 3: wfc::encodeGamma(e, gamma, v); break;
      case 4: symbols.encode(e, v); break;
    }
  }
  std::vector<uint8_t> out;
  e.finish(out);
  return out;
}

// True when every symbol decodes to its value and the stream ends exactly.
bool decodesExactly(const Mix& m, const std::vector<uint8_t>& bytes, std::string* why = nullptr) {
  RansDecoder d(bytes.data(), bytes.size());
  BitModel bits[4];
  GammaModel gamma;
  SymbolModel symbols(34);
  for (size_t i = 0; i < m.kinds.size(); ++i) {
    uint32_t v = 0;
    switch (m.kinds[i]) {
      case 0: v = bits[i % 4].decode(d); break;
      case 1: v = d.bits(11); break;
      case 2: v = d.wideBits(32); break;
      case 3: v = wfc::decodeGamma(d, gamma); break;
      case 4: v = symbols.decode(d); break;
    }
    if (v != m.values[i]) {
      if (why) *why = "symbol " + std::to_string(i);
      return false;
    }
  }
  if (!d.finishedExactly() && why) *why = "not finished exactly";
  return d.finishedExactly();
}

TEST(RansCoder, decodesWhatItEncodedAndConsumesEveryByte) {
  std::mt19937 rng(7);
  for (int run = 0; run < 200; ++run) {
    const Mix m = randomMix(rng, int(rng() % 3000));
    const std::vector<uint8_t> bytes = encodeMix(m);
    ASSERT_EQ(bytes.size() % 2, 0u) << "a state and whole words";
    std::string why;
    ASSERT_TRUE(decodesExactly(m, bytes, &why)) << "run " << run << ": " << why;
  }
}

TEST(RansCoder, gammaCodesItsWholeRange) {
  const uint32_t values[] = {0, 1, 2, 3, 1000, 0x7FFFFFFFu, 0xFFFFFFFDu, 0xFFFFFFFEu};
  RansEncoder e;
  GammaModel gamma;
  for (uint32_t v : values) wfc::encodeGamma(e, gamma, v);
  std::vector<uint8_t> bytes;
  e.finish(bytes);
  RansDecoder d(bytes.data(), bytes.size());
  GammaModel back;
  for (uint32_t v : values) EXPECT_EQ(wfc::decodeGamma(d, back), v);
  EXPECT_TRUE(d.finishedExactly());
}

TEST(RansCoder, decoderNoticesTruncationPaddingAndABadState) {
  std::mt19937 rng(3);
  const Mix m = randomMix(rng, 5000);
  const std::vector<uint8_t> bytes = encodeMix(m);
  ASSERT_TRUE(decodesExactly(m, bytes));
  for (size_t cut : {size_t(1), size_t(2), size_t(3), bytes.size() - 4, bytes.size()})
    EXPECT_FALSE(decodesExactly(m, std::vector<uint8_t>(bytes.begin(), bytes.end() - long(cut)))) << cut;
  for (const std::vector<uint8_t>& tail : std::vector<std::vector<uint8_t>>{{0}, {0, 0}, {0xff, 0xff}}) {
    std::vector<uint8_t> padded = bytes;
    padded.insert(padded.end(), tail.begin(), tail.end());
    EXPECT_FALSE(decodesExactly(m, padded)) << tail.size();
  }
  std::vector<uint8_t> low = bytes;
  low[2] = low[3] = 0;  // an initial state below 2^16
  EXPECT_FALSE(decodesExactly(m, low));
  // No symbol at all: the state alone, and nothing else, is a whole stream.
  RansEncoder e;
  std::vector<uint8_t> empty;
  e.finish(empty);
  EXPECT_EQ(empty.size(), 4u);
  EXPECT_TRUE(RansDecoder(empty.data(), empty.size()).finishedExactly());
}

TEST(RansCoder, aSymbolModelKeepsEverySymbolCodableWhateverItSaw) {
  // After a long run of one symbol every other symbol must still decode:
  // no frequency may reach 0, however skewed the counts.
  SymbolModel model(20), twin(20);
  RansEncoder e;
  std::vector<uint32_t> sent;
  for (int i = 0; i < 20000; ++i) sent.push_back(i % 5000 == 4999 ? uint32_t(i / 5000) + 15 : 3);
  for (uint32_t s : sent) model.encode(e, s);
  std::vector<uint8_t> bytes;
  e.finish(bytes);
  RansDecoder d(bytes.data(), bytes.size());
  for (uint32_t s : sent) ASSERT_EQ(twin.decode(d), s);
  EXPECT_TRUE(d.finishedExactly());
  // And the skew pays: 20000 symbols, almost all the same, in well under a
  // bit each.
  EXPECT_LT(bytes.size() * 8, sent.size() / 8);
}

TEST(RansCoder, encodeMatchesGoldenBytes) {
  // Pins the coder (format-spec 2.4): the state layout, the renormalisation,
  // the models' adaptation. A change here is a format change.
  std::mt19937 rng(1);
  const std::vector<uint8_t> bytes = encodeMix(randomMix(rng, 40));
  std::string hex;
  char b[3];
  for (uint8_t x : bytes) std::snprintf(b, sizeof b, "%02x", x), hex += b;
  EXPECT_EQ(hex, "cc370100d7319361d0f992bdd8f864e9fab9215ce66a6f02f005df02d52950f7742de426142f3f99efaa3d11b9878f8c13c4fd6f2b158a9107fa41336c01c877140131c4be6e3b1c8d094f463b05500a");
}

}  // namespace
