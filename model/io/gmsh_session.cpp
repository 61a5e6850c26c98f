#include "model/io/gmsh_session.hpp"

#include <algorithm>
#include <clocale>
#include <gmsh.h>
#include <omp.h>

namespace blunt {
namespace {

// The lock of every Gmsh session. This mutex is blunt's only piece of global mutable state: it
// mirrors a global that already exists inside Gmsh (its single model and option set).
std::mutex& gmsh_mutex() {
  static std::mutex mutex;
  return mutex;
}

std::string current_numeric_locale() {
  const char* name = std::setlocale(LC_NUMERIC, nullptr);
  return name ? name : "C";
}

} // namespace

GmshSession::GmshSession()
    : lock_(gmsh_mutex()), omp_threads_(omp_get_max_threads()),
      numeric_locale_(current_numeric_locale()) {
  try {
    gmsh::initialize(0, nullptr, /*readConfigFiles=*/false); // user gmshrc must not matter
    gmsh::option::setNumber("General.Terminal", 0);          // print nothing
    // Never ask: without this, Gmsh prints a question ("Your choice of mesh element sizes will
    // likely produce a very large mesh. Do you really want to continue?") and reads the answer
    // from stdin (Msg::GetAnswer), which hangs an unattended run. With it, every question takes
    // its default answer; blunt refuses such meshes itself before Gmsh sees them.
    gmsh::option::setNumber("General.NoPopup", 1);
  } catch (...) {
    close();
    throw; // lock_ is released as the constructed member unwinds
  }
}

GmshSession::~GmshSession() {
  close();
}

void GmshSession::close() noexcept {
  try {
    gmsh::finalize();
  } catch (...) { // nothing useful to do with a failure to tear down
  }
  omp_set_num_threads(omp_threads_);
  std::setlocale(LC_NUMERIC, numeric_locale_.c_str());
}

std::unordered_map<std::size_t, index_t>
dense_node_ids(const std::vector<std::size_t>& element_nodes) {
  std::vector<std::size_t> used = element_nodes;
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());
  std::unordered_map<std::size_t, index_t> id;
  id.reserve(used.size());
  for (std::size_t i = 0; i < used.size(); ++i)
    id.emplace(used[i], static_cast<index_t>(i));
  return id;
}

} // namespace blunt
