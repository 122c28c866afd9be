#include "core/file_io.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "helpers.h"

namespace relievo {

namespace fs = std::filesystem;

TEST(FileIo, AtomicWriteLeavesOnlyTheFinalFile) {
  const auto dir = test::output_dir("atomic");
  write_file_atomic(dir / "sub" / "a.txt", std::string("hello"));
  const auto bytes = read_file(dir / "sub" / "a.txt");
  EXPECT_EQ(std::string(bytes.begin(), bytes.end()), "hello");
  int files = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir / "sub")) ++files;
  EXPECT_EQ(files, 1);
}

TEST(FileIo, UncommittedAtomicPathLeavesNothing) {
  const auto dir = test::output_dir("atomic_abort");
  {
    AtomicPath atomic(dir / "b.bin");
    std::FILE* f = std::fopen(atomic.temporary().c_str(), "wb");
    std::fputs("partial", f);
    std::fclose(f);
  }
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(FileIo, WriteIntoAFileInPlaceOfAFolderIsAnIoError) {
  const auto dir = test::output_dir("atomic_blocked");
  write_file_atomic(dir / "file", std::string("x"));
  EXPECT_THROW(write_file_atomic(dir / "file" / "child.txt", std::string("y")), IoError);
}

TEST(FileIo, MissingFileAndFolderAreInputErrors) {
  const auto dir = test::output_dir("read_missing");
  EXPECT_THROW(read_file(dir / "nope"), InputError);
  EXPECT_THROW(read_file(dir), InputError);
}

}  // namespace relievo
