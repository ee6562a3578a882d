#include "datasets/checksums.h"

#include <isa-l/crc.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <vector>

#include "datasets/dataset_format.h"
#include "datasets/file_util.h"
#include "sim/core/errors.h"

namespace gaitbench::datasets {

namespace fs = std::filesystem;

std::string file_checksum(const fs::path& path) {
  StdioFile file(std::fopen(path.c_str(), "rb"));
  if (!file) throw sim::RuntimeFailure(path.string() + ": cannot read: " + std::strerror(errno));
  // zlib's CRC-32 (reflected IEEE), by ISA-L's folding code: several times faster, same value.
  uint32_t crc = 0;
  std::vector<unsigned char> buffer(1 << 16);
  size_t n = 0;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), file.get())) > 0) {
    crc = crc32_gzip_refl(crc, buffer.data(), n);
  }
  if (std::ferror(file.get()) != 0) {
    throw sim::RuntimeFailure(path.string() + ": cannot read: " + std::strerror(errno));
  }
  char text[16];
  std::snprintf(text, sizeof(text), "%08lx", static_cast<unsigned long>(crc));
  return std::string("crc32:") + text;
}

std::map<std::string, std::string> sequence_checksums(const fs::path& dir) {
  std::map<std::string, std::string> sums;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::end(it);
       it.increment(ec)) {
    const fs::path& p = it->path();
    const std::string name = p.filename().string();
    if (!it->is_regular_file(ec) || name.front() == '.' || p.extension() == ".png") continue;
    const std::string relative = fs::relative(p, dir).generic_string();
    if (relative == kManifestFile) continue;
    sums[relative] = file_checksum(p);
  }
  if (ec) throw sim::RuntimeFailure(dir.string() + ": cannot list: " + ec.message());
  return sums;
}

}  // namespace gaitbench::datasets
