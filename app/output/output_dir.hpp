// The output directory of a run, written as a whole or not at all. Results go into
// "<dir>.partial" and are renamed to <dir> only when the run is over (completed or stopped
// unstable), so a crash or kill never leaves a mixture of old and new results in <dir>.
//
// An existing <dir> is replaced only when it is empty or holds a report.json (a previous blunt
// result), and "<dir>.partial" only when it is empty or carries blunt's marker file: blunt never
// deletes a directory it did not write.
#pragma once

#include <filesystem>
#include <string>

namespace blunt {

class OutputDirectory {
public:
  explicit OutputDirectory(std::filesystem::path final_dir);

  // Throws InputError when <dir> or <dir>.partial exists and is not blunt's to replace, or
  // when <dir> cannot be created (a file or a folder without write permission above it).
  // Touches nothing on disk: call it before validation is over.
  void check_replaceable() const;
  // Creates a fresh "<dir>.partial" (removing a stale one) and returns it.
  std::filesystem::path begin();
  // Replaces <dir> by the staged directory.
  void commit();

  const std::filesystem::path& final_dir() const { return final_; }
  const std::filesystem::path& staging_dir() const { return staging_; }

private:
  std::filesystem::path final_;
  std::filesystem::path staging_;
};

} // namespace blunt
