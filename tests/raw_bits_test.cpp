// Raw bits beside a rANS stream (format-spec 2.6, common/raw_bits.h): any
// run of fields of 0 to 32 bits reads back, least significant bit first;
// the reader rejects truncation, an extra byte and set padding bits; the
// stream's split into rANS part and raw bytes rejects a size that runs past
// the stream.
#include <gtest/gtest.h>

#include <random>
#include <utility>
#include <vector>

#include "common/raw_bits.h"

namespace {

using wfc::RawBitReader;
using wfc::RawBitWriter;

std::vector<std::pair<uint64_t, int>> randomFields(std::mt19937& rng, int count) {
  std::vector<std::pair<uint64_t, int>> fields;
  for (int i = 0; i < count; ++i) {
    const int bits = int(rng() % 33);
    const uint64_t value = ((uint64_t(rng()) << 32) | rng()) & ((uint64_t(1) << bits) - 1);
    fields.emplace_back(value, bits);
  }
  return fields;
}

std::vector<uint8_t> written(const std::vector<std::pair<uint64_t, int>>& fields) {
  RawBitWriter w;
  for (const auto& [value, bits] : fields) w.put(value, bits);
  std::vector<uint8_t> out;
  w.finish(out);
  return out;
}

bool readsBack(const std::vector<std::pair<uint64_t, int>>& fields, const std::vector<uint8_t>& bytes) {
  RawBitReader r(bytes.data(), bytes.size());
  bool same = true;
  for (const auto& [value, bits] : fields) same &= r.get(bits) == value;
  return same && r.finishedExactly();
}

TEST(RawBits, fieldsReadBackAndFillExactlyTheirBytes) {
  std::mt19937 rng(5);
  for (int run = 0; run < 50; ++run) {
    const auto fields = randomFields(rng, int(rng() % 200));
    uint64_t total = 0;
    for (const auto& f : fields) total += uint64_t(f.second);
    const std::vector<uint8_t> bytes = written(fields);
    EXPECT_EQ(bytes.size(), (total + 7) / 8);
    EXPECT_TRUE(readsBack(fields, bytes)) << run;
  }
  // Least significant bit first: 1 then 0b10 then 0b101 is 0b101'10'1.
  EXPECT_EQ(written({{1, 1}, {2, 2}, {5, 3}}), std::vector<uint8_t>{0x2d});
}

TEST(RawBits, readerRejectsTruncationAnExtraByteAndSetPadding) {
  std::mt19937 rng(6);
  auto fields = randomFields(rng, 100);
  fields.emplace_back(1, 3);  // ends inside a byte: padding bits follow
  uint64_t total = 0;
  for (const auto& f : fields) total += uint64_t(f.second);
  ASSERT_NE(total % 8, 0u);
  const std::vector<uint8_t> bytes = written(fields);
  ASSERT_TRUE(readsBack(fields, bytes));
  EXPECT_FALSE(readsBack(fields, std::vector<uint8_t>(bytes.begin(), bytes.end() - 1)));
  std::vector<uint8_t> longer = bytes;
  longer.push_back(0);
  EXPECT_FALSE(readsBack(fields, longer));
  std::vector<uint8_t> padded = bytes;
  padded.back() |= 0x80;  // a padding bit set
  EXPECT_FALSE(readsBack(fields, padded));
  // Past the end a read gives zeros and latches the overrun.
  RawBitReader r(bytes.data(), bytes.size());
  for (uint64_t k = 0; k < total; ++k) r.get(1);
  EXPECT_FALSE(r.overrun());
  EXPECT_EQ(r.get(32), 0u);
  EXPECT_TRUE(r.overrun());
}

TEST(RawBits, splitReadsTheRansPartsSizeAndRejectsOneRunningPastTheStream) {
  wfc::RansEncoder rc;
  rc.putBits(5, 3);
  RawBitWriter raw;
  raw.put(0xabc, 12);
  std::vector<uint8_t> stream;
  wfc::writeRansWithRawBits(rc, raw, stream);
  wfc::RansAndRawParts parts;
  ASSERT_TRUE(wfc::splitRansAndRawBits(stream.data(), stream.size(), "test", parts).ok());
  EXPECT_EQ(parts.rans_size, 4u);  // the final state alone: one symbol needs no word
  EXPECT_EQ(parts.raw_size, 2u);
  EXPECT_EQ(parts.rans, stream.data() + 1);
  std::vector<uint8_t> too_long = stream;
  too_long[0] = uint8_t(stream.size());  // more rANS bytes than follow
  EXPECT_EQ(wfc::splitRansAndRawBits(too_long.data(), too_long.size(), "test", parts).code,
            wfc::Error::kCorruptStream);
  EXPECT_EQ(wfc::splitRansAndRawBits(stream.data(), 0, "test", parts).code, wfc::Error::kCorruptStream);
  const uint8_t unfinished_varint[] = {0x80};
  EXPECT_EQ(wfc::splitRansAndRawBits(unfinished_varint, 1, "test", parts).code, wfc::Error::kCorruptStream);
}

}  // namespace
