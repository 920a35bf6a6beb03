#pragma once
// An output directory that appears complete or not at all.
//
// Everything is written into a sibling `<out>.tmp-<pid>-XXXXXX` (mkdtemp), held under flock(2)
// while its owner lives. commit() publishes it with ONE rename: renameat2(RENAME_EXCHANGE) swaps
// it with an existing `<out>` (then the old tree, now under the staging name, is removed), or a
// plain rename(2) when `<out>` does not exist. A kill at any instant therefore leaves either the
// old `<out>` or the new one, never a mix and never no `<out>` at all; what remains is a staging
// directory beside `<out>`.
// Cleaning up: the destructor removes an uncommitted staging directory (exceptions, bad input);
// install_staging_cleanup_on_signals() makes SIGINT/SIGTERM/SIGHUP remove every live staging
// directory before the process dies of the signal; and every new StagingDir first removes the
// staging directories of `<out>` left by killed runs (owner pid gone and lock free).
// write_file_atomically() does the same for a single file (tmp file + rename).
#include <filesystem>
#include <string>

namespace armbench::experiment {

class StagingDir {
 public:
  explicit StagingDir(std::filesystem::path final_dir);
  ~StagingDir();
  StagingDir(const StagingDir&) = delete;
  StagingDir& operator=(const StagingDir&) = delete;

  const std::filesystem::path& path() const { return tmp_; }  ///< where to write
  const std::filesystem::path& final_path() const { return final_; }
  void commit();  ///< atomically publish; after this path() is gone and final_path() holds the files

 private:
  std::filesystem::path final_, tmp_;
  int lock_fd_ = -1;
  bool committed_ = false;
};

/// Removes the staging directories of `final_dir` whose owner is gone (a kill -9); returns how many.
int remove_stale_staging_dirs(const std::filesystem::path& final_dir);

/// For a command-line program: SIGINT, SIGTERM and SIGHUP remove every live staging directory,
/// then the process dies of the signal (its default action). Call once, before threads start.
void install_staging_cleanup_on_signals();

void write_file_atomically(const std::filesystem::path& file, const std::string& content);

}  // namespace armbench::experiment
