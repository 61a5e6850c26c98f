#include "model/solver/rate_bins.hpp"

#include "model/solver/element_forces.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace blunt {

template <class F> void for_each_contact_node(const Model& m, const SolverState& s, F&& take) {
  const ContactState& cs = s.contact;
  for (size_t p = 0; p < m.contacts.size() && p < cs.pairs.size(); ++p) {
    const ContactPair& pair = m.contacts[p];
    for (int side = 0; side < 2; ++side) {
      const ContactSurface& slave = cs.surfaces[side == 0 ? pair.surface_a : pair.surface_b];
      const ContactSurface& master = cs.surfaces[side == 0 ? pair.surface_b : pair.surface_a];
      const ContactSide& cside = cs.pairs[p].sides[static_cast<size_t>(side)];
      // Face ids as the lists hold them: until the next search after an erosion they may name
      // faces of the surface before it was re-extracted.
      const auto take_face = [&](index_t f) {
        if (f < 0 || static_cast<size_t>(f) >= master.faces.size()) return;
        for (const index_t n : master.faces[static_cast<size_t>(f)])
          take(n);
      };
      if (pair.method == ContactMethod::tied) { // the ties, made once
        for (size_t k = 0; k < cside.hits.size() && k < slave.nodes.size(); ++k)
          if (cside.hits[k].face >= 0) {
            take(slave.nodes[k]);
            take_face(cside.hits[k].face);
          }
        continue;
      }
      const CandidateLists& c = cside.candidates;
      for (const index_t k : cside.active) {
        if (static_cast<size_t>(k) >= slave.nodes.size()) continue;
        take(slave.nodes[static_cast<size_t>(k)]);
        if (static_cast<size_t>(k) + 1 < c.offsets.size())
          for (index_t i = c.offsets[k]; i < c.offsets[k + 1]; ++i)
            take_face(c.faces[static_cast<size_t>(i)]);
        if (k < static_cast<index_t>(cside.hits.size()) && cside.hits[k].face >= 0)
          take_face(cside.hits[k].face);
      }
    }
  }
}

// Contact pairs' participants: the slave nodes a search found near the other surface (the
// active slots) and the nodes of the faces they may touch; the tied nodes and their faces.
// A surface far from the other part (the skin away from the fist) keeps its own rate.
std::vector<unsigned char> nodes_at_fine_rate(const Model& m, const SolverState& s) {
  std::vector<unsigned char> fine(m.x0.size(), 0);
  for (size_t n = 0; n < m.x0.size(); ++n)
    if (m.node_rigid_body[n] >= 0) fine[n] = 1;
  for_each_contact_node(m, s, [&](index_t n) { fine[n] = 1; });
  for (const PressurisedVolume& v : m.volumes)
    for (const index_t n : v.nodes)
      fine[n] = 1;
  for (const MembraneSet& ms : m.membranes)
    for (const index_t n : ms.nodes)
      fine[n] = 1;
  return fine;
}

namespace {

// Elements of each bin in runs of one block, cut into chunks of at most element_chunk_size.
void chunk_bins(const Model& m, SubcycleState& sub) {
  sub.level_chunks.assign(static_cast<size_t>(sub.levels), {});
  for (size_t b = 0; b < m.blocks.size(); ++b) {
    const std::vector<std::uint8_t>& level = sub.element_level[b];
    const auto count = static_cast<index_t>(level.size());
    for (index_t first = 0; first < count;) {
      index_t last = first + 1;
      while (last < count && level[last] == level[first] && last - first < element_chunk_size)
        ++last;
      sub.level_chunks[level[first]].push_back({static_cast<int>(b), first, last});
      first = last;
    }
  }
}

} // namespace

void bin_by_stable_step(const Model& m, real step_scale, real fine_dt, int max_level,
                        SolverState& s) {
  SubcycleState& sub = s.subcycle;
  const bool first = !sub.on();
  // Elements above bin 0 whose step at the end of the cycle fell below the one their bin took
  // (bin 0 follows the smallest step at every binning, as the single-rate step does).
  if (!first)
    for (size_t b = 0; b < m.blocks.size(); ++b)
      for (size_t e = 0; e < sub.element_level[b].size(); ++e)
        if (s.blocks[b].alive[e] && sub.element_level[b][e] > 0 &&
            step_scale * s.blocks[b].stable_dt[e] <
                sub.fine_dt * real(1 << sub.element_level[b][e]) * (1 - 1e-12))
          ++sub.late_elements;
  const std::vector<unsigned char> fine = nodes_at_fine_rate(m, s);
  const auto top = static_cast<std::uint8_t>(std::max(0, max_level));
  sub.node_level.assign(m.x0.size(), top);
  for (size_t n = 0; n < fine.size(); ++n)
    if (fine[n]) sub.node_level[n] = 0;
  if (first) sub.fine_nodes_at_start = std::count(fine.begin(), fine.end(), 1);
  // Each node in the smallest bin of its elements' own; each element in the smallest bin of its
  // nodes (its fastest node's rate).
  for (size_t b = 0; b < m.blocks.size(); ++b) {
    const TetBlock& block = m.blocks[b];
    for (index_t e = 0; e < block.size(); ++e) {
      if (!s.blocks[b].alive[e]) continue;
      const auto own =
          static_cast<std::uint8_t>(own_bin(step_scale * s.blocks[b].stable_dt[e], fine_dt, top));
      if (first) {
        if (sub.own_bins_at_start.size() <= own) sub.own_bins_at_start.resize(own + 1u, 0);
        ++sub.own_bins_at_start[own];
      }
      for (const index_t n : block.nodes[e])
        sub.node_level[n] = std::min(sub.node_level[n], own);
    }
  }
  int used = 0;
  sub.element_level.resize(m.blocks.size());
  for (size_t b = 0; b < m.blocks.size(); ++b) {
    const TetBlock& block = m.blocks[b];
    sub.element_level[b].assign(static_cast<size_t>(block.size()), 0);
    for (index_t e = 0; e < block.size(); ++e) {
      if (!s.blocks[b].alive[e]) continue; // eroded: in bin 0, where it costs a check
      const auto& t = block.nodes[e];
      const std::uint8_t level = std::min(
          {sub.node_level[t[0]], sub.node_level[t[1]], sub.node_level[t[2]], sub.node_level[t[3]]});
      sub.element_level[b][e] = level;
      used = std::max<int>(used, level);
    }
  }
  // Nodes of no alive element (rigid, orphaned) step with the slowest bin in use at most: a
  // node bin above it would step past the cycle.
  for (std::uint8_t& level : sub.node_level)
    level = std::min<std::uint8_t>(level, static_cast<std::uint8_t>(used));
  sub.levels = used + 1;
  sub.fine_dt = fine_dt;
  sub.cycle_step = 0;
  sub.pending_fine.clear(); // the contact participants are in bin 0 now
  if (first) sub.half_before.assign(m.x0.size(), 0);
  if (sub.element_updates.size() < static_cast<size_t>(sub.levels))
    sub.element_updates.resize(static_cast<size_t>(sub.levels), 0);
  ++sub.rebins;
  chunk_bins(m, sub);
  if (first) {
    sub.elements_at_start.assign(static_cast<size_t>(sub.levels), 0);
    for (size_t b = 0; b < m.blocks.size(); ++b)
      for (size_t e = 0; e < sub.element_level[b].size(); ++e)
        if (s.blocks[b].alive[e]) ++sub.elements_at_start[sub.element_level[b][e]];
  }
}

void select_due_chunks(SubcycleState& sub) {
  sub.due_chunks.clear();
  sub.due_dt.clear();
  for (int level = 0; level < sub.levels; ++level) {
    if (!sub.due(level)) break; // a bin is due only when every faster one is
    const real dt = sub.fine_dt * real(1 << level);
    for (const BlockRange& c : sub.level_chunks[static_cast<size_t>(level)]) {
      sub.due_chunks.push_back(c);
      sub.due_dt.push_back(dt);
      sub.element_updates[static_cast<size_t>(level)] += c.last - c.first;
    }
  }
}

void queue_contact_nodes(const Model& m, SolverState& s) {
  SubcycleState& sub = s.subcycle;
  if (!sub.on()) return;
  for_each_contact_node(m, s, [&](index_t n) {
    if (sub.node_level[n] != 0) sub.pending_fine.push_back(n);
  });
  std::sort(sub.pending_fine.begin(), sub.pending_fine.end());
  sub.pending_fine.erase(std::unique(sub.pending_fine.begin(), sub.pending_fine.end()),
                         sub.pending_fine.end());
}

void lower_pending_nodes(const Model& m, SolverState& s) {
  SubcycleState& sub = s.subcycle;
  if (sub.pending_fine.empty()) return;
  std::vector<index_t> first_corner; // of each block, ascending: a corner's block by bisection
  for (const TetBlock& b : m.blocks)
    first_corner.push_back(b.first_corner);
  bool lowered = false;
  std::vector<index_t> waiting;
  for (const index_t n : sub.pending_fine) {
    if (!sub.due(sub.node_level[n])) { // mid-interval: it joins at its next update
      waiting.push_back(n);
      continue;
    }
    sub.node_level[n] = 0;
    // Its elements are due now (their bin is at most its own): from here on at the fine rate.
    for (index_t k = m.node_corner_offsets[n]; k < m.node_corner_offsets[n + 1]; ++k) {
      const index_t corner = m.node_corners[k];
      const auto block = std::upper_bound(first_corner.begin(), first_corner.end(), corner) -
                         first_corner.begin() - 1;
      if (block < 0) continue;
      const TetBlock& b = m.blocks[static_cast<size_t>(block)];
      if (corner >= b.first_corner + 4 * b.size()) continue; // a perfusion or capsule corner
      sub.element_level[static_cast<size_t>(block)][(corner - b.first_corner) / 4] = 0;
    }
    lowered = true;
  }
  sub.pending_fine = std::move(waiting);
  if (lowered) chunk_bins(m, sub);
}

} // namespace blunt
