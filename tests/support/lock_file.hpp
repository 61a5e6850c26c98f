// A folder's lock file as blunt writes it (app/output/folder_lock.hpp), for the lock tests: owned
// by process `pid` on this host.
#pragma once

#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace blunt::testing {

inline void write_lock_file(const std::filesystem::path& lock, long pid) {
  char host[256] = {};
  ::gethostname(host, sizeof host - 1);
  std::ofstream(lock) << "pid " << pid << "\nhost " << host << "\n";
}

} // namespace blunt::testing
