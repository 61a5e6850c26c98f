// [[contact]] entries -> contact surfaces and pairs of the model, with the check for parts that
// overlap at the start (refused, or the penetrating nodes moved out).
#pragma once

#include "model/data/model.hpp"

#include <map>
#include <string>
#include <vector>

namespace blunt {

// Needs m.parts, m.materials and m.x0; may move nodes of m.x0 (initial_penetration = "move"),
// so it runs before any reference geometry is computed from x0.
// `settled`: the positions came out of the case's [settle] stage, so pairs of parts that were
// in it start with the overlap their contact springs had at rest, and are not checked.
void build_contacts(const Case& c, const std::map<std::string, int, std::less<>>& part_index,
                    const std::vector<std::vector<std::array<index_t, 4>>>& part_tets, Model& m,
                    bool settled);

} // namespace blunt
