#include "app/output/output_dir.hpp"

#include "model/core/error.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <unistd.h>

namespace blunt {
namespace {

namespace fs = std::filesystem;

constexpr const char* marker_name = ".blunt-partial";

bool is_empty_dir(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(p, ec) && fs::is_empty(p, ec);
}

bool path_exists(const fs::path& p) {
  std::error_code ec;
  return fs::exists(fs::symlink_status(p, ec));
}

bool is_blunt_result(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(p, ec) && !fs::is_symlink(p, ec) &&
         fs::is_regular_file(p / "report.json", ec);
}

bool is_blunt_staging(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(p, ec) && !fs::is_symlink(p, ec) && fs::exists(p / marker_name, ec);
}

[[noreturn]] void refuse(const fs::path& p, const std::string& why) {
  throw InputError({p.string(), 0, ""}, why,
                   "choose another output directory with -o, or move this one away; blunt "
                   "replaces only empty directories and its own earlier results");
}

[[noreturn]] void refuse_unusable(const fs::path& p, const std::string& why) {
  throw InputError({p.string(), 0, ""}, why,
                   "choose an output directory in a folder you can write, with -o DIR");
}

// The deepest part of `p` that exists ("." for a relative path none of which exists).
fs::path existing_ancestor(fs::path p) {
  while (!p.empty() && !path_exists(p))
    p = p.parent_path();
  return p.empty() ? fs::path(".") : p;
}

// Refuses an output directory whose folder cannot hold it (and its staging sibling): the
// deepest existing folder above it must be a writable directory. A run as root passes the
// permission test on any folder but a read-only file system's.
void check_creatable(const fs::path& final_dir) {
  const fs::path parent = final_dir.parent_path();
  const fs::path folder = existing_ancestor(parent.empty() ? fs::path(".") : parent);
  std::error_code ec;
  if (!fs::is_directory(folder, ec))
    refuse_unusable(final_dir, "the output directory cannot be made: '" + folder.string() +
                                   "' is a file, not a folder");
  if (::access(folder.c_str(), W_OK | X_OK) != 0)
    refuse_unusable(final_dir, "the output directory cannot be made in '" + folder.string() +
                                   "': " + std::strerror(errno));
}

} // namespace

OutputDirectory::OutputDirectory(fs::path final_dir)
    : final_(final_dir.lexically_normal()), staging_(final_) {
  if (!final_.has_filename()) final_ = final_.parent_path(); // "out/bar/" -> "out/bar"
  staging_ = final_;
  staging_ += ".partial";
  fs::path lock_file = final_;
  lock_file += ".lock";
  lock_ = std::make_unique<FolderLock>(lock_file, final_);
}

OutputDirectory::~OutputDirectory() = default;

void OutputDirectory::check_replaceable() const {
  if (final_.empty() || final_ == "." || final_ == "..")
    refuse(final_,
           "the output directory must be a directory of its own, not '" + final_.string() + "'");
  if (path_exists(final_) && !is_empty_dir(final_) && !is_blunt_result(final_))
    refuse(final_, "the output directory exists and does not hold an earlier blunt result");
  if (path_exists(staging_) && !is_empty_dir(staging_) && !is_blunt_staging(staging_))
    refuse(staging_, "the staging directory exists and was not made by blunt");
  check_creatable(final_);
}

fs::path OutputDirectory::begin() {
  check_replaceable();
  lock_->acquire();
  try {
    if (path_exists(staging_)) fs::remove_all(staging_);
    fs::create_directories(staging_);
  } catch (const fs::filesystem_error& e) { // e.g. a folder made read-only after the check
    refuse_unusable(final_, "cannot create the staging directory '" + staging_.string() +
                                "' beside it: " + e.code().message());
  }
  std::ofstream(staging_ / marker_name)
      << "blunt writes this run here; it becomes " << final_.filename().string() << " when done\n";
  return staging_;
}

bool OutputDirectory::abandon() noexcept {
  std::error_code ec;
  fs::remove_all(staging_, ec);
  const bool gone = !ec && !fs::exists(staging_, ec);
  lock_->release();
  return gone;
}

void OutputDirectory::commit() {
  fs::remove(staging_ / marker_name);
  if (path_exists(final_)) {
    if (!is_empty_dir(final_) && !is_blunt_result(final_)) // appeared while we ran
      refuse(final_, "the output directory appeared during the run and is not a blunt result; "
                     "the results are in " +
                         staging_.string());
    fs::remove_all(final_);
  }
  fs::rename(staging_, final_);
  lock_->release();
}

} // namespace blunt
