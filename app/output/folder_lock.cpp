#include "app/output/folder_lock.hpp"

#include "model/core/error.hpp"

#include <cerrno>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <string>
#include <unistd.h>

namespace blunt {
namespace {

namespace fs = std::filesystem;

std::string host_name() {
  char name[256] = {};
  if (::gethostname(name, sizeof name - 1) != 0) return "unknown";
  return name;
}

struct LockOwner {
  long pid = 0;
  std::string host;
};

// "pid <n>\nhost <name>\n", as lock() writes it; pid 0 when the file is unreadable or empty
// (a writer that died between creating and filling it).
LockOwner read_owner(const fs::path& lock) {
  LockOwner o;
  std::ifstream in(lock);
  std::string key;
  while (in >> key) {
    if (key == "pid") in >> o.pid;
    if (key == "host") in >> o.host;
  }
  return o;
}

bool alive_here(const LockOwner& o) {
  if (o.pid <= 0) return false;
  return ::kill(static_cast<pid_t>(o.pid), 0) == 0 || errno == EPERM;
}

} // namespace

FolderLock::FolderLock(fs::path lock_file, fs::path folder)
    : lock_(std::move(lock_file)), folder_(std::move(folder)) {}

FolderLock::~FolderLock() {
  release();
}

void FolderLock::acquire() {
  if (held_) return;
  if (lock_.has_parent_path()) { // "out/default.lock" in a fresh checkout: out/ is not there yet
    std::error_code ec;
    fs::create_directories(lock_.parent_path(), ec);
    if (ec)
      throw InputError({folder_.string(), 0, ""},
                       "cannot make the folder '" + lock_.parent_path().string() +
                           "' for the lock file: " + ec.message(),
                       "choose a folder you can write, with -o DIR");
  }
  const std::string me = "pid " + std::to_string(::getpid()) + "\nhost " + host_name() + "\n";
  for (int attempt = 0; attempt < 2; ++attempt) {
    const int fd = ::open(lock_.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
    if (fd >= 0) {
      const bool written = ::write(fd, me.data(), me.size()) == static_cast<ssize_t>(me.size());
      ::close(fd);
      if (!written) {
        ::unlink(lock_.c_str());
        throw InputError({folder_.string(), 0, ""},
                         "cannot write the lock file '" + lock_.string() + "'",
                         "choose a folder you can write, with -o DIR");
      }
      held_ = true;
      return;
    }
    if (errno != EEXIST)
      throw InputError({folder_.string(), 0, ""},
                       "cannot create the lock file '" + lock_.string() +
                           "': " + std::strerror(errno),
                       "choose a folder you can write, with -o DIR");
    const LockOwner owner = read_owner(lock_);
    const bool same_host = owner.host.empty() || owner.host == host_name();
    if (same_host && alive_here(owner))
      throw InputError({folder_.string(), 0, ""},
                       "another blunt run (process " + std::to_string(owner.pid) +
                           ") is writing this output directory (lock " + lock_.string() + ")",
                       "wait for it to finish, or choose another output directory with -o");
    if (!same_host)
      throw InputError({folder_.string(), 0, ""},
                       "a blunt run on host '" + owner.host + "' (process " +
                           std::to_string(owner.pid) + ") holds this output directory (lock " +
                           lock_.string() + ")",
                       "wait for it to finish, or choose another output directory with -o; if no "
                       "run on that host writes it any more, delete the lock file");
    // The owner is gone: its lock is stale. Take it over (another run may win the race for it,
    // and is then the owner the second attempt finds).
    std::error_code ec;
    fs::remove(lock_, ec);
    took_over_ = true;
  }
  throw InputError({folder_.string(), 0, ""},
                   "another blunt run took the lock of this output directory (" + lock_.string() +
                       ") at the same moment",
                   "choose another output directory with -o");
}

void FolderLock::release() noexcept {
  if (!held_) return;
  ::unlink(lock_.c_str());
  held_ = false;
}

} // namespace blunt
