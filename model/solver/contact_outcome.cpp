#include "model/solver/contact_outcome.hpp"

#include "model/contact/kinematic_deformable.hpp"

#include <algorithm>
#include <iomanip>
#include <sstream>

namespace blunt {

namespace {

const char* method_name(ContactMethod method) {
  switch (method) {
  case ContactMethod::kinematic:
    return "kinematic";
  case ContactMethod::tied:
    return "tied";
  case ContactMethod::penalty:
    break;
  }
  return "penalty";
}

constexpr const char* remedy = "use method = \"kinematic\" for a rigid part, raise penalty_scale, "
                               "or refine the mesh";

// The part of the pair whose surface (as erosion left it) holds `node`.
std::string part_of_node(const Model& m, const SolverState& s, const ContactPair& pair,
                         index_t node) {
  for (const int surface : {pair.surface_a, pair.surface_b}) {
    const ContactSurface& cs = s.contact.surfaces[static_cast<size_t>(surface)];
    if (std::binary_search(cs.nodes.begin(), cs.nodes.end(), node))
      return m.parts[static_cast<size_t>(cs.part)].name;
  }
  return "?";
}

} // namespace

std::string ContactOutcome::track(const Model& m, const SolverState& s) {
  peak_.resize(m.contacts.size());
  std::string stop;
  for (size_t p = 0; p < m.contacts.size(); ++p) {
    const ContactPairState& ps = s.contact.pairs[p];
    peak_[p].first = std::max(peak_[p].first, ps.force_on_a.norm());
    peak_[p].second = std::max(peak_[p].second, ps.max_penetration);
    if (!stop.empty() || !m.contacts[p].stop_on_release || ps.released_nodes == 0) continue;
    std::ostringstream o;
    o << "contact '" << m.contacts[p].name << "': " << ps.released_nodes
      << " nodes went deeper than the depth limit of the faces they were behind at t = " << s.time
      << " s and were released (they pass through); " << remedy
      << " (released_nodes = \"stop\" stopped the run)";
    stop = o.str();
  }
  return stop;
}

void ContactOutcome::summarize(const Model& m, const SolverState& s, RunStatistics& stats) const {
  stats.contacts.clear();
  for (size_t p = 0; p < m.contacts.size(); ++p) {
    const ContactPairState& ps = s.contact.pairs[p];
    ContactPairSummary c;
    c.name = m.contacts[p].name;
    c.method = method_name(m.contacts[p].method);
    if (p < peak_.size()) c.peak_force = peak_[p].first, c.max_penetration = peak_[p].second;
    c.released_nodes = static_cast<long>(ps.released.size());
    c.released_peak = ps.released_peak;
    c.first_release_time = ps.first_release_time;
    c.first_release_node = ps.first_release_node;
    c.first_release_position = ps.first_release_position;
    if (c.released_nodes > 0) {
      c.first_release_part = part_of_node(m, s, m.contacts[p], ps.first_release_node);
      const Vec3 mm = 1e3 * c.first_release_position;
      std::ostringstream o;
      o << "contact '" << c.name << "': " << c.released_nodes
        << " nodes went deeper than the depth limit of the faces they were behind (first at t = "
        << c.first_release_time << " s, node " << c.first_release_node << " of '"
        << c.first_release_part << "' at (" << std::fixed << std::setprecision(1) << mm.x() << ", "
        << mm.y() << ", " << mm.z() << ") mm" << std::defaultfloat << std::setprecision(6)
        << "; at most " << c.released_peak
        << " in one step) and were released: parts passed through each other, so forces and "
           "injuries after that time are not a result; "
        << remedy;
      stats.warnings.push_back(o.str());
    }
    stats.contacts.push_back(c);
  }
  const KinematicSolveStats& k = s.contact.kinematic_solves;
  stats.kinematic_solves = k;
  stats.kinematic_sweep_cap = kinematic_sweep_cap;
  // A solve at the cap leaves its residual in the contact forces of that step; a few are harmless
  // (the next step starts from them), many mean the forces are not those of the constraints.
  if (k.solves > 0 && k.at_cap > k.solves / 100) {
    std::ostringstream o;
    o << "the kinematic contact impulses stopped unconverged at the " << kinematic_sweep_cap
      << "-sweep cap in " << k.at_cap << " of " << k.solves
      << " steps (first at t = " << k.first_cap_time
      << " s): contact forces there carry the residual (report.json "
         "run.kinematic_contact_solves; docs/contact.md)";
    stats.warnings.push_back(o.str());
  }
}

} // namespace blunt
