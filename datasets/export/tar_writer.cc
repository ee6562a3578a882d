#include "datasets/export/tar_writer.h"

#include <archive.h>
#include <archive_entry.h>

#include <memory>
#include <system_error>

#include "datasets/file_util.h"
#include "sim/core/errors.h"

namespace gaitbench::datasets {

namespace {
struct EntryDeleter {
  void operator()(archive_entry* e) const { archive_entry_free(e); }
};
}  // namespace

TarWriter::TarWriter(std::filesystem::path path)
    : path_(std::move(path)), tmp_(temporary_sibling(path_)) {
  archive_ = archive_write_new();
  if (archive_ == nullptr) throw sim::RuntimeFailure(path_.string() + ": cannot start a tar");
  // pax_restricted: plain ustar headers unless a name needs more. No padding of the last block
  // beyond the tar standard's 512 bytes, so sizes are predictable.
  if (archive_write_set_format_pax_restricted(archive_) != ARCHIVE_OK ||
      archive_write_set_bytes_in_last_block(archive_, 1) != ARCHIVE_OK ||
      archive_write_open_filename(archive_, tmp_.c_str()) != ARCHIVE_OK) {
    fail("cannot write");
  }
}

TarWriter::~TarWriter() {
  if (archive_ != nullptr) {
    archive_write_free(archive_);  // closes the file
    std::error_code ignored;
    std::filesystem::remove(tmp_, ignored);
  }
}

void TarWriter::fail(const char* what) {
  std::string reason = archive_ != nullptr && archive_error_string(archive_) != nullptr
                           ? archive_error_string(archive_)
                           : "unknown error";
  throw sim::RuntimeFailure(path_.string() + ": " + what + ": " + reason);
}

void TarWriter::add(const std::string& name, std::string_view data) {
  std::unique_ptr<archive_entry, EntryDeleter> entry(archive_entry_new());
  archive_entry_set_pathname(entry.get(), name.c_str());
  archive_entry_set_size(entry.get(), static_cast<la_int64_t>(data.size()));
  archive_entry_set_filetype(entry.get(), AE_IFREG);
  archive_entry_set_perm(entry.get(), 0644);
  archive_entry_set_mtime(entry.get(), 0, 0);  // fixed: the same samples give the same bytes
  archive_entry_set_uid(entry.get(), 0);
  archive_entry_set_gid(entry.get(), 0);
  if (archive_write_header(archive_, entry.get()) != ARCHIVE_OK) fail("cannot add a member");
  if (archive_write_data(archive_, data.data(), data.size()) !=
      static_cast<la_ssize_t>(data.size())) {
    fail("cannot write");
  }
  bytes_ += member_bytes(data.size());
}

void TarWriter::close() {
  if (archive_write_close(archive_) != ARCHIVE_OK) fail("cannot finish");
  archive_write_free(archive_);
  archive_ = nullptr;
  std::error_code ec;
  std::filesystem::rename(tmp_, path_, ec);
  if (ec) {
    std::filesystem::remove(tmp_, ec);
    throw sim::RuntimeFailure(path_.string() + ": cannot rename into place: " + ec.message());
  }
}

}  // namespace gaitbench::datasets
