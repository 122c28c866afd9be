#include "core/file_io.h"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "core/error.h"

namespace relievo {

namespace fs = std::filesystem;

std::vector<uint8_t> read_file(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(path.string(), "no such file");
  if (fs::is_directory(path, ec)) throw InputError(path.string(), "is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), std::string("cannot open: ") + std::strerror(errno));
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  in.seekg(0, std::ios::beg);
  std::vector<uint8_t> bytes(size_t(std::max<std::streamoff>(size, 0)));
  if (!bytes.empty() && !in.read(reinterpret_cast<char*>(bytes.data()), size))
    throw InputError(path.string(), "read failed");
  return bytes;
}

void ensure_directory(const fs::path& path) {
  if (path.empty()) return;
  std::error_code ec;
  fs::create_directories(path, ec);
  if (ec || !fs::is_directory(path)) throw IoError(path.string(), "cannot create folder: " + ec.message());
}

namespace {
fs::path temporary_sibling(const fs::path& target) {
  static std::atomic<unsigned> counter{0};
  fs::path tmp = target;
  tmp += ".tmp." + std::to_string(getpid()) + "." + std::to_string(counter++);
  return tmp;
}
}  // namespace

AtomicPath::AtomicPath(fs::path target) : target_(std::move(target)) {
  ensure_directory(target_.parent_path());
  temporary_ = temporary_sibling(target_);
}

AtomicPath::~AtomicPath() {
  if (!committed_) {
    std::error_code ec;
    fs::remove(temporary_, ec);
  }
}

void AtomicPath::commit() {
  std::error_code ec;
  fs::rename(temporary_, target_, ec);
  if (ec) throw IoError(target_.string(), "cannot move the finished file into place: " + ec.message());
  committed_ = true;
}

void write_file_atomic(const fs::path& path, std::span<const uint8_t> bytes) {
  AtomicPath atomic(path);
  FILE* file = std::fopen(atomic.temporary().c_str(), "wb");
  if (!file) throw IoError(path.string(), std::string("cannot write: ") + std::strerror(errno));
  const size_t written = bytes.empty() ? 0 : std::fwrite(bytes.data(), 1, bytes.size(), file);
  const bool flushed = std::fflush(file) == 0;
  const bool closed = std::fclose(file) == 0;
  if (written != bytes.size() || !flushed || !closed)
    throw IoError(path.string(), std::string("write failed: ") + std::strerror(errno));
  atomic.commit();
}

void write_file_atomic(const fs::path& path, const std::string& text) {
  write_file_atomic(path, std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(text.data()), text.size()));
}

}  // namespace relievo
