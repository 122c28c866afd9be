// Whole-file reading and atomic writing: an output file never carries its final name until it is complete
// (written to a temporary sibling, flushed, then renamed over the target).
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace relievo {

/// Reads a whole regular file. Throws InputError: missing, unreadable, a directory, or not a regular
/// file (a FIFO, socket or device is refused without blocking on it).
std::vector<uint8_t> read_file(const std::filesystem::path& path);

/// Writes bytes to path atomically. Creates missing parent folders. Throws IoError.
void write_file_atomic(const std::filesystem::path& path, std::span<const uint8_t> bytes);
void write_file_atomic(const std::filesystem::path& path, const std::string& text);

/// Creates a folder (and its parents) for output. Throws IoError when it cannot.
void ensure_directory(const std::filesystem::path& path);

/// A temporary path beside target (same folder, so a rename is atomic) for writers that need a filename,
/// e.g. libraries that only write to paths. commit() renames it to the target; destruction without commit
/// removes it.
class AtomicPath {
 public:
  explicit AtomicPath(std::filesystem::path target);
  ~AtomicPath();
  AtomicPath(const AtomicPath&) = delete;
  AtomicPath& operator=(const AtomicPath&) = delete;

  const std::filesystem::path& temporary() const { return temporary_; }
  /// Renames the temporary file onto the target. Throws IoError.
  void commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path temporary_;
  bool committed_ = false;
};

}  // namespace relievo
