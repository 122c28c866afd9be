#include "core/file_io.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include "core/error.h"

namespace relievo {

namespace fs = std::filesystem;

std::vector<uint8_t> read_file(const fs::path& path) {
  // Opened without blocking and checked on the open descriptor: a FIFO or a device named as an input
  // must be refused at once, not waited on (opening a FIFO for reading blocks until a writer appears),
  // and the file checked is the file read.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    if (errno == ENOENT || errno == ENOTDIR) throw InputError(path.string(), "no such file");
    throw InputError(path.string(), std::string("cannot open: ") + std::strerror(errno));
  }
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat status {};
  if (::fstat(fd, &status) != 0)
    throw InputError(path.string(), std::string("cannot read: ") + std::strerror(errno));
  if (S_ISDIR(status.st_mode)) throw InputError(path.string(), "is a directory, not a file");
  if (!S_ISREG(status.st_mode))
    throw InputError(path.string(), "is not a regular file (a FIFO, socket or device); refused");
  std::vector<uint8_t> bytes(size_t(std::max<off_t>(status.st_size, 0)));
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t got = ::read(fd, bytes.data() + done, bytes.size() - done);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) throw InputError(path.string(), std::string("read failed: ") + std::strerror(errno));
    if (got == 0) throw InputError(path.string(), "read failed: the file shrank while it was read");
    done += size_t(got);
  }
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
  write_file_atomic(path,
                    std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(text.data()), text.size()));
}

}  // namespace relievo
