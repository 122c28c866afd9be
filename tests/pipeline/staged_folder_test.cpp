#include "pipeline/staged_folder.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/file_io.h"
#include "helpers.h"

namespace relievo {
namespace {

namespace fs = std::filesystem;

// The names in a folder, sorted.
std::vector<std::string> names(const fs::path& folder) {
  std::vector<std::string> list;
  for (const fs::directory_entry& e : fs::directory_iterator(folder))
    list.push_back(e.path().filename().string());
  std::sort(list.begin(), list.end());
  return list;
}

TEST(StagedFolder, PublishesANewFolderWhole) {
  const fs::path dir = test::output_dir("staged_new");
  {
    StagedFolder staged(dir / "out");
    EXPECT_EQ(staged.path().parent_path(), fs::absolute(dir).lexically_normal());
    EXPECT_EQ(staged.path().filename().string().rfind(".out.tmp-", 0), 0u);
    write_file_atomic(staged.path() / "a.txt", std::string("a"));
    write_file_atomic(staged.path() / "b.txt", std::string("b"));
    EXPECT_FALSE(fs::exists(dir / "out")) << "nothing is published before publish()";
    staged.publish();
    EXPECT_EQ(staged.final_path("a.txt"), dir / "out" / "a.txt");
  }
  EXPECT_EQ(names(dir / "out"), (std::vector<std::string>{"a.txt", "b.txt"}));
  EXPECT_EQ(names(dir), (std::vector<std::string>{"out"})) << "no staging folder is left";
  const fs::perms perms = fs::status(dir / "out").permissions();
  EXPECT_NE(perms & fs::perms::others_read, fs::perms::none)
      << "an ordinary folder, not mkdtemp's private one";
}

TEST(StagedFolder, PublishesIntoAnExistingFolderKeepingOtherFiles) {
  const fs::path dir = test::output_dir("staged_existing");
  write_file_atomic(dir / "out" / "old.txt", std::string("old"));
  write_file_atomic(dir / "out" / "a.txt", std::string("stale"));
  {
    StagedFolder staged(dir / "out/");  // a trailing separator names the same folder
    write_file_atomic(staged.path() / "a.txt", std::string("new"));
    staged.publish();
  }
  EXPECT_EQ(names(dir / "out"), (std::vector<std::string>{"a.txt", "old.txt"}));
  const std::vector<uint8_t> a = read_file(dir / "out" / "a.txt");
  EXPECT_EQ(std::string(a.begin(), a.end()), "new");
  EXPECT_EQ(names(dir), (std::vector<std::string>{"out"}));
}

TEST(StagedFolder, AFailedJobLeavesNothing) {
  const fs::path dir = test::output_dir("staged_failed");
  try {
    StagedFolder staged(dir / "out");
    write_file_atomic(staged.path() / "outline.png", std::string("x"));
    throw GeometryError("a later stage failed");
  } catch (const GeometryError&) {
  }
  EXPECT_TRUE(names(dir).empty());
}

TEST(StagedFolder, AFolderInTheWayStopsThePublishBeforeAnythingMoves) {
  const fs::path dir = test::output_dir("staged_blocked");
  fs::create_directories(dir / "out" / "b.txt");
  {
    StagedFolder staged(dir / "out");
    write_file_atomic(staged.path() / "a.txt", std::string("a"));
    write_file_atomic(staged.path() / "b.txt", std::string("b"));
    EXPECT_THROW(staged.publish(), IoError);
  }
  EXPECT_EQ(names(dir / "out"), (std::vector<std::string>{"b.txt"}));
  EXPECT_TRUE(fs::is_directory(dir / "out" / "b.txt"));
  EXPECT_EQ(names(dir), (std::vector<std::string>{"out"}));
}

TEST(StagedFolder, RejectsEmptyPathsAndFiles) {
  const fs::path dir = test::output_dir("staged_bad");
  EXPECT_THROW(StagedFolder(""), UsageError);
  EXPECT_THROW(StagedFolder("/"), UsageError);
  write_file_atomic(dir / "file", std::string("x"));
  EXPECT_THROW(StagedFolder(dir / "file"), IoError);
  EXPECT_EQ(names(dir), (std::vector<std::string>{"file"}));
}

}  // namespace
}  // namespace relievo
