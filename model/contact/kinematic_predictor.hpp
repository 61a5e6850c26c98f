// The predictor and detection shared by the kinematic pairs (kinematic_contact.cpp against a
// rigid part, kinematic_deformable.cpp between two deformable ones): every slave node a pair can
// touch is moved to t_{n+1} with all the other forces, and those that would then lie behind
// their nearest master face (at the master's predicted positions) are the pair's constraints.
#pragma once

#include "model/contact/pseudo_normal.hpp"
#include "model/data/state.hpp"

#include <vector>

namespace blunt {

// What the active slots of a side held at the last step (by active index): the face in contact
// (-1: none) and the nearest candidate face (the search's hint). The slots' hits are reset.
struct LastHits {
  std::vector<index_t> face, nearest;
  std::vector<Vec3> force; // the contact force the slot carried last step (zero if none), N
};
LastHits take_last_hits(ContactSide& side);

// v(n+1/2) of a deformable node under every force applied so far (elements, gravity, penalty
// pairs, kinematic pairs earlier in pair order), without this pair's correction.
Vec3 free_velocity(const Model& m, const SolverState& s, index_t n, real dt_v);

// For each active slot of `side` (ContactSide::active): its predicted position into
// s.contact.x_predicted, and its hit at t_{n+1} - the nearest master face at the predicted
// positions (which must already hold the master's nodes), the clipped foot-point weights, the
// depth behind it (> 0, within the face's depth limit) and its normal in hit.force - or
// hit.face = -1; hit.released for a node past the limit of its nearest face or of
// `last.face[i]`, the face that held it at the last step; `last.nearest[i]` bounds the search
// (the face found is the same). Returns the free velocities, by active index.
//
// closest_point_gap: a node is behind the master surface when the pseudo-normal at its closest
// point says so (pseudo_normal.hpp: right at concave edges and vertices too, where the nearest
// face's own normal is not), and its gap is the distance to that point, along the direction from
// the node to it, rather than the depth behind the face's plane. Near a vertex a node can be a
// few micrometres from the surface but tens behind a face's plane, and the nearest face of the
// vertex's fan changes from step to step: closing the plane's gap in one step then throws the
// node sideways (the coarse torso's liver in its lumps: tangential velocities growing 0.5 -> 9
// -> 42 m/s over three steps, then the run blew up).
// The closest-point judgement of one slave node at p whose nearest candidate face is `nearest`
// (-1: none), held by face `held` at the last step (-1: none): a contact (inside by the
// pseudo-normal, gap within the face's depth limit), a release, or nothing.
//
// Deeper than the depth limit, a node the pair held at the last step has gone through: a step
// moves a node micrometres, the limit is a fraction of a face. One it did not hold cannot have
// got there in a step, and is beyond the reach of its candidate list instead: the broad phase
// lists every face within a depth limit of a node, not necessarily its nearest, and the
// pseudo-normal test holds only at the nearest point of the whole surface. Such a node is
// nothing. (Found on the default torso at 5.89 ms: a lump node 6.1 mm outside the liver, judged
// inside face 2905 at 7.8 mm because the nearer faces of that face's fan were not its
// candidates, was reported released.)
enum class ClosestPointVerdict { none, contact, released };
struct ClosestPointHit {
  ClosestPointVerdict verdict = ClosestPointVerdict::none;
  SurfacePoint point; // set for a contact
  real gap = 0;       // m, for a contact
};
ClosestPointHit judge_closest_point(const Vec3& p, index_t nearest, index_t held,
                                    const ContactSurface& master, const std::vector<Vec3>& x);

std::vector<Vec3> predict_slave_hits(const Model& m, SolverState& s, const ContactSurface& slave,
                                     const ContactSurface& master, ContactSide& side,
                                     const LastHits& last, real dt_v, real dt,
                                     bool closest_point_gap = false);

} // namespace blunt
