#include "pipeline/staged_folder.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <string>
#include <system_error>
#include <vector>

#include "core/error.h"
#include "core/file_io.h"

namespace relievo {

namespace fs = std::filesystem;

namespace {

// The absolute, normalised folder path without a trailing separator ("out/" and "out" are one folder).
fs::path folder_path(const fs::path& given) {
  if (given.empty()) throw UsageError("the output folder must not be empty");
  fs::path path = fs::absolute(given).lexically_normal();
  if (path.filename().empty()) path = path.parent_path();
  if (path.filename().empty() || path == path.root_path())
    throw UsageError("'" + given.string() + "' cannot be an output folder");
  return path;
}

[[noreturn]] void fail(const fs::path& path, const std::string& why) {
  throw IoError(path.string(), why);
}

}  // namespace

StagedFolder::StagedFolder(const fs::path& target) : given_(target), target_(folder_path(target)) {
  std::error_code error;
  if (fs::exists(target_, error) && !fs::is_directory(target_, error))
    fail(given_, "exists and is not a folder");
  ensure_directory(target_.parent_path());
  std::string name = ".";
  name += target_.filename().string();
  name += ".tmp-XXXXXX";
  std::string pattern = (target_.parent_path() / name).string();
  if (::mkdtemp(pattern.data()) == nullptr) fail(target_.parent_path(), std::strerror(errno));
  staging_ = pattern;
  // mkdtemp makes the folder private; the published folder gets the permissions of any new folder.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  fs::permissions(staging_, fs::perms::all & ~fs::perms(mask), error);
}

StagedFolder::~StagedFolder() {
  if (published_) return;
  std::error_code ignored;
  fs::remove_all(staging_, ignored);
}

void StagedFolder::publish() {
  std::error_code error;
  if (!fs::exists(target_, error)) {
    fs::rename(staging_, target_, error);
    if (error) fail(given_, error.message());
    published_ = true;
    return;
  }
  std::vector<fs::path> names;
  for (const fs::directory_entry& entry : fs::directory_iterator(staging_)) {
    names.push_back(entry.path().filename());
    if (fs::is_directory(target_ / names.back(), error))
      fail(final_path(names.back()), "is a folder; nothing was written");
  }
  for (const fs::path& name : names) {
    fs::rename(staging_ / name, target_ / name, error);
    if (error) fail(final_path(name), error.message());
  }
  fs::remove(staging_, error);
  published_ = true;
}

}  // namespace relievo
