#pragma once
// An LZF compressor (Marc Lehmann's liblzf stream format, the one PCL's binary_compressed PCD
// files hold and pcl::lzfDecompress reads), written here so the gaitbench binary does not load
// PCL (and through it VTK, OpenNI, boost...) for the PCD export. The stream is a sequence of
//   000LLLLL + L+1 literal bytes                        (1..32 literals)
//   LLLooooo oooooooo          back reference, L in 1..6: copy L+2 bytes from o+1 bytes back
//   111ooooo LLLLLLLL oooooooo back reference of L+9 bytes (9..264), o+1 in 1..8192 bytes back
// Matches are found greedily through a hash of the next 3 bytes; the bytes differ from PCL's own
// compressor, the decompressed data do not.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace gaitbench::datasets {

// The most bytes the stream of `n` input bytes can take: all literals, a control byte per 32,
// plus one (every back reference saves at least the control byte of the literal run after it).
constexpr size_t lzf_max_compressed_size(size_t n) { return n + n / 32 + 1; }

class LzfCompressor {
 public:
  LzfCompressor();
  // Compresses `in` into `out` (at least lzf_max_compressed_size(in.size()) bytes, else
  // std::length_error); returns the stream's length, 0 for empty input. The same input gives the
  // same bytes whatever was compressed before.
  size_t compress(std::span<const uint8_t> in, std::span<uint8_t> out);

 private:
  std::vector<uint32_t> last_seen_;  // hash of 3 bytes -> the latest input position with it
};

}  // namespace gaitbench::datasets
