// The output directory of a run, written as a whole or not at all. Results go into
// "<dir>.partial" and are renamed to <dir> only when the run is over (completed or stopped
// unstable), so a crash or kill never leaves a mixture of old and new results in <dir>.
//
// An existing <dir> is replaced only when it is empty or holds a report.json (a previous blunt
// result), and "<dir>.partial" only when it is empty or carries blunt's marker file: blunt never
// deletes a directory it did not write.
//
// One writer at a time: begin() takes the lock "<dir>.lock" (app/output/folder_lock.hpp), so a
// second run into the same directory is refused while the first lives; it goes with the
// OutputDirectory (commit, or its destruction on any error).
#pragma once

#include "app/output/folder_lock.hpp"

#include <filesystem>
#include <memory>
#include <string>

namespace blunt {

class OutputDirectory {
public:
  explicit OutputDirectory(std::filesystem::path final_dir);
  ~OutputDirectory();
  OutputDirectory(const OutputDirectory&) = delete;
  OutputDirectory& operator=(const OutputDirectory&) = delete;

  // Throws InputError when <dir> or <dir>.partial exists and is not blunt's to replace, or
  // when <dir> cannot be created (a file or a folder without write permission above it).
  // Touches nothing on disk: call it before validation is over.
  void check_replaceable() const;
  // Takes the lock (throws InputError naming the live owner when another run holds it), then
  // creates a fresh "<dir>.partial" (removing a stale one) and returns it.
  std::filesystem::path begin();
  // Replaces <dir> by the staged directory and gives the lock back.
  void commit();
  // After a failure to write the results (a full disk): removes the staged directory, so that
  // nothing half-written holds the disk, and gives the lock back; <dir> is left as it was.
  // Never throws; returns whether the staged directory is gone.
  bool abandon() noexcept;
  // Whether begin() took over a lock left by a run that is gone (for the run's warnings).
  bool took_over_stale_lock() const { return lock_->took_over_stale(); }

  const std::filesystem::path& final_dir() const { return final_; }
  const std::filesystem::path& staging_dir() const { return staging_; }

private:
  std::filesystem::path final_;
  std::filesystem::path staging_;
  std::unique_ptr<FolderLock> lock_; // "<dir>.lock"
};

} // namespace blunt
