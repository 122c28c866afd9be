// StagedFolder: all-or-nothing output. A job writes its products into a hidden sibling of the output
// folder (.NAME.tmp-XXXXXX beside NAME, so renames stay on one file system) and publishes them together
// at the end: a missing output folder is the staging folder renamed in one step; an existing one gets
// each product renamed into it (replacing files of the same names, leaving others alone). When the job
// fails before publish(), the destructor removes the staging folder: no product of the job is left.
#pragma once

#include <filesystem>

namespace relievo {

class StagedFolder {
 public:
  /// Creates the staging folder (and the output folder's missing parents).
  /// @throws UsageError for an empty path or one without a folder name (e.g. "/"); IoError when the
  ///         staging folder cannot be created or `target` exists and is not a folder.
  explicit StagedFolder(const std::filesystem::path& target);
  /// Removes the staging folder and everything in it unless published.
  ~StagedFolder();
  StagedFolder(const StagedFolder&) = delete;
  StagedFolder& operator=(const StagedFolder&) = delete;

  /// Where the products are written.
  const std::filesystem::path& path() const { return staging_; }
  /// The output folder, as given.
  const std::filesystem::path& target() const { return given_; }
  /// The final path of product `name`: target() / name.
  std::filesystem::path final_path(const std::filesystem::path& name) const { return given_ / name; }

  /// Moves every product into the output folder. @throws IoError when a rename fails or a product's
  /// name is taken by a folder there (checked before anything moves).
  void publish();

 private:
  std::filesystem::path given_;    // as the user wrote it (for messages and returned paths)
  std::filesystem::path target_;   // absolute, normalised
  std::filesystem::path staging_;  // the hidden sibling
  bool published_ = false;
};

}  // namespace relievo
