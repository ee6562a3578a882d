// The LZF streams of datasets/export/lzf.h decompressed by PCL's own pcl::lzfDecompress (what
// pcl::io::loadPCDFile runs on binary_compressed data): worst cases for the compressor's
// bookkeeping (no match at all, one long run, the longest matches and farthest offsets, a literal
// run of exactly 32, sizes 0 and 1) must come back byte for byte and within the size bound.

#include "datasets/export/lzf.h"

#include <gtest/gtest.h>
#include <pcl/io/lzf.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <vector>

namespace gaitbench::datasets {
namespace {

// Compresses `data`, checks the bound, decompresses with PCL into a buffer of exactly the
// original size and returns the compressed length.
size_t round_trip(const std::vector<uint8_t>& data) {
  LzfCompressor lzf;
  std::vector<uint8_t> packed(lzf_max_compressed_size(data.size()));
  const size_t n = lzf.compress(data, packed);
  EXPECT_LE(n, lzf_max_compressed_size(data.size()));
  if (data.empty()) {
    EXPECT_EQ(n, 0u);  // pcl::lzfDecompress reads one control byte even of an empty stream
    return n;
  }
  std::vector<uint8_t> back(data.size());
  const unsigned got = pcl::lzfDecompress(packed.data(), static_cast<unsigned>(n), back.data(),
                                          static_cast<unsigned>(back.size()));
  EXPECT_EQ(got, data.size());
  EXPECT_TRUE(back == data) << "the decompressed bytes differ, size " << data.size();
  return n;
}

std::vector<uint8_t> random_bytes(size_t n, uint32_t seed) {
  std::mt19937 rng(seed);
  std::vector<uint8_t> v(n);
  for (uint8_t& b : v) b = static_cast<uint8_t>(rng() >> 24);
  return v;
}

TEST(LzfTest, EmptyAndSingleByteInputs) {
  EXPECT_EQ(round_trip({}), 0u);
  EXPECT_EQ(round_trip({0x00}), 2u);  // a control byte and the literal
  EXPECT_EQ(round_trip({0xff}), 2u);
  EXPECT_EQ(round_trip({7, 7}), 3u);
  EXPECT_EQ(round_trip({7, 7, 7}), 4u);  // no earlier position to refer to
}

TEST(LzfTest, IncompressibleDataTakesTheWholeBoundAndComesBack) {
  for (const size_t n : {31u, 32u, 33u, 64u, 1000u, 65536u, 1u << 20}) {
    const std::vector<uint8_t> data = random_bytes(n, static_cast<uint32_t>(n));
    const size_t packed = round_trip(data);
    // Literals in runs of 32, but for the odd 3 bytes that recur by chance.
    EXPECT_GT(packed, n) << n;
    EXPECT_LE(packed, n + (n + 31) / 32) << n;
  }
}

TEST(LzfTest, AllZeroAndLongRunsShrinkToTheirBackReferences) {
  for (const size_t n : {4u, 264u, 265u, 266u, 8193u, 4915200u}) {
    const size_t packed = round_trip(std::vector<uint8_t>(n, 0));
    // One literal, then references of up to 264 bytes (3 bytes each) reaching 1 byte back.
    EXPECT_LE(packed, 2 + 3 * ((n - 1 + 263) / 264) + 1) << n;
  }
  // A run of NaN floats as the export's planes hold them where there is no reading.
  std::vector<uint8_t> nan_run;
  for (int i = 0; i < 100000; ++i) nan_run.insert(nan_run.end(), {0x00, 0x00, 0xc0, 0x7f});
  EXPECT_LT(round_trip(nan_run), nan_run.size() / 50);
}

TEST(LzfTest, FarthestOffsetsAndLongestMatchesAreEncodedRight) {
  // A random block repeated at distances around the 8192-byte window: 8192 back is the farthest
  // an offset reaches, 8193 is out of it.
  for (const size_t distance : {8191u, 8192u, 8193u, 9000u}) {
    std::vector<uint8_t> data = random_bytes(distance, 1);
    const std::vector<uint8_t> repeat(data.begin(), data.begin() + 600);
    data.insert(data.end(), repeat.begin(), repeat.end());
    const size_t packed = round_trip(data);
    const size_t literals_only = distance + (distance + 31) / 32;
    if (distance <= 8192) {
      EXPECT_LT(packed, literals_only + 40) << distance;  // the repeat went into references
    } else {
      EXPECT_GT(packed, data.size()) << distance;  // out of reach: literals only
    }
  }
  // Matches of every length from 3 to past 264 after a literal run of each length to 33.
  std::vector<uint8_t> data = random_bytes(300, 2);
  std::mt19937 rng(3);
  for (size_t length = 3; length <= 270; ++length) {
    const std::vector<uint8_t> noise = random_bytes(1 + length % 33, static_cast<uint32_t>(length));
    data.insert(data.end(), noise.begin(), noise.end());
    const size_t from = rng() % 30;
    data.insert(data.end(), data.begin() + from, data.begin() + from + length);
  }
  round_trip(data);
}

TEST(LzfTest, MixedDataComesBackWhateverWasCompressedBefore) {
  // Structured data with short repeats, the same bytes whether or not the compressor saw other
  // input first.
  std::vector<uint8_t> data;
  std::mt19937 rng(4);
  for (int i = 0; i < 200000; ++i) data.push_back(static_cast<uint8_t>((i / 7) % 13 + rng() % 2));
  LzfCompressor fresh;
  LzfCompressor used;
  std::vector<uint8_t> a(lzf_max_compressed_size(data.size()));
  std::vector<uint8_t> b(a.size());
  const std::vector<uint8_t> other = random_bytes(100000, 5);
  std::vector<uint8_t> scratch(lzf_max_compressed_size(other.size()));
  used.compress(other, scratch);
  const size_t na = fresh.compress(data, a);
  const size_t nb = used.compress(data, b);
  ASSERT_EQ(na, nb);
  EXPECT_TRUE(std::equal(a.begin(), a.begin() + static_cast<long>(na), b.begin()));
  EXPECT_LT(round_trip(data), data.size());
}

TEST(LzfTest, AnOutputBelowTheBoundIsRefused) {
  LzfCompressor lzf;
  const std::vector<uint8_t> data(100, 1);
  std::vector<uint8_t> out(lzf_max_compressed_size(data.size()) - 1);
  EXPECT_THROW(lzf.compress(data, out), std::length_error);
}

}  // namespace
}  // namespace gaitbench::datasets
