// A fresh folder under the system's temporary directory, named by a tag and the process id, and
// removed with everything in it when the test is done (also when an assertion fails), unless the
// environment sets BLUNT_KEEP_SCRATCH (to look at a test's files afterwards).
#pragma once

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace blunt::testing {

struct ScratchFolder {
  std::filesystem::path path;
  explicit ScratchFolder(const std::string& tag)
      : path(std::filesystem::temp_directory_path() /
             ("blunt_" + tag + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~ScratchFolder() {
    if (!std::getenv("BLUNT_KEEP_SCRATCH")) std::filesystem::remove_all(path);
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  void write(const std::string& name, const std::string& text) const {
    std::ofstream(path / name) << text;
  }
};

} // namespace blunt::testing
