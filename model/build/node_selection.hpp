// Resolves a NodeSelection from the case (by part, box or named node set) to model node ids.
#pragma once

#include "model/data/model.hpp"

#include <map>
#include <string>
#include <vector>

namespace blunt {

struct NodeSelector {
  const Case& case_;
  const Model& model;
  const std::map<std::string, int, std::less<>>& part_index;
  const std::vector<std::vector<index_t>>& part_nodes;
  const std::map<std::string, std::vector<index_t>, std::less<>>& node_sets;

  // Ascending node ids; throws InputError when the selection names nothing or selects no node.
  std::vector<index_t> select(const NodeSelection& s) const;
};

} // namespace blunt
