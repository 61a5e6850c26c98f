// One writer per folder: a lock file created exclusively, holding the owner's process id and
// host. Acquiring it while a live process on this host holds it, or while a process on another
// host does, throws InputError naming the owner and the way out; a lock whose owner on this host
// is gone (killed, crashed: its process id is free) is stale and taken over. The lock is given
// back by release() or the destructor, so an exception anywhere after acquire() releases it.
#pragma once

#include <filesystem>

namespace blunt {

class FolderLock {
public:
  // `lock_file` is the lock; `folder` the folder it guards, named in the messages.
  FolderLock(std::filesystem::path lock_file, std::filesystem::path folder);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

  void acquire();
  void release() noexcept;
  bool held() const { return held_; }
  // Whether acquire() took over a stale lock (worth a warning: that run's output was left).
  bool took_over_stale() const { return took_over_; }

private:
  std::filesystem::path lock_, folder_;
  bool held_ = false;
  bool took_over_ = false;
};

} // namespace blunt
