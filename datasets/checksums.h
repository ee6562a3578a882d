#pragma once
// Checksums of a sequence's small files (CSVs, JSON, scene.yaml, mesh targets), kept in the
// manifest, so an edited or damaged CSV is found by `gaitbench info` even when its shape is intact.
// PNG frames carry their own CRCs (per chunk, and zlib's Adler-32), which decoding checks. CRC-32
// (zlib's, the one of gzip and PNG) detects damage and accidental edits; it is not a signature.

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>

namespace gaitbench::datasets {

// "crc32:89abcdef" of the file's bytes; throws sim::RuntimeFailure when it cannot be read.
std::string file_checksum(const std::filesystem::path& path);

// Every regular file under `dir` except frame images (*.png), the manifest and hidden
// (temporary) files, by path relative to `dir` with '/' separators, sorted.
std::map<std::string, std::string> sequence_checksums(const std::filesystem::path& dir);

}  // namespace gaitbench::datasets
