#pragma once
// A tar archive written through libarchive (POSIX pax/ustar), member by member, under a temporary
// name renamed into place by close(). Members are plain files with fixed owner, mode and time, so
// the same contents give the same bytes.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

struct archive;

namespace gaitbench::datasets {

class TarWriter {
 public:
  // Throws sim::RuntimeFailure when the file cannot be created.
  explicit TarWriter(std::filesystem::path path);
  ~TarWriter();  // an unclosed archive is discarded
  TarWriter(const TarWriter&) = delete;
  TarWriter& operator=(const TarWriter&) = delete;

  void add(const std::string& name, std::string_view data);
  // Finishes the archive and renames it into place.
  void close();

  // What add() will have written with a member of `size` bytes: a 512-byte header and the data
  // padded to 512 (names under 100 bytes; longer ones add a pax header).
  static uint64_t member_bytes(uint64_t size) { return 512 + (size + 511) / 512 * 512; }
  static constexpr uint64_t kEndBytes = 1024;  // two zero blocks close a tar
  uint64_t bytes() const { return bytes_; }    // members written so far, as member_bytes counts

 private:
  [[noreturn]] void fail(const char* what);

  std::filesystem::path path_;
  std::filesystem::path tmp_;
  archive* archive_ = nullptr;
  uint64_t bytes_ = 0;
};

}  // namespace gaitbench::datasets
