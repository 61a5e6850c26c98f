// One Gmsh session at a time: the lock and the initialize/finalize pair every caller of the
// Gmsh C++ API in blunt goes through (model/io/msh_reader.cpp, model/mesh/volume_mesher.cpp).
#pragma once

#include "model/core/types.hpp"

#include <cstddef>
#include <mutex>
#include <string>
#include <unordered_map>
#include <vector>

namespace blunt {

// Holds the process-wide Gmsh lock and an initialized Gmsh (empty model, no config files read,
// nothing printed, no question ever read from stdin) for its lifetime; the destructor finalizes
// Gmsh and then releases the lock.
//
// Gmsh keeps one process-wide model and option set, so two sessions at the same time would
// corrupt each other: a second GmshSession waits until the first is destroyed. Gmsh 4.8's
// initialize also calls omp_set_num_threads(1) and sets LC_NUMERIC to "C", and finalize undoes
// neither; the session restores both (the calling thread's OpenMP thread count and the numeric
// locale), so a solver run after an import keeps all its threads.
//
// Gmsh 4.8 reports errors by throwing std::string (not std::exception): initialize sets
// General.AbortOnError = 2. Callers catch it and turn it into an InputError.
class GmshSession {
public:
  GmshSession();
  ~GmshSession();
  GmshSession(const GmshSession&) = delete;
  GmshSession& operator=(const GmshSession&) = delete;

private:
  void close() noexcept;
  std::unique_lock<std::mutex> lock_; // first member: taken before Gmsh is touched
  int omp_threads_;
  std::string numeric_locale_;
};

// Dense 0-based indices, in ascending tag order, for the Gmsh node tags that appear in
// `element_nodes` (the flat node list of getElementsByType). Nodes no element uses get none:
// they would have no mass in the solver.
std::unordered_map<std::size_t, index_t>
dense_node_ids(const std::vector<std::size_t>& element_nodes);

} // namespace blunt
