// Kinematic contact of a deformable part's surface nodes on a rigid part's faces, the
// predictor-corrector of explicit codes (Hallquist, Goudreau & Benson, CMAME 51 (1985) 107,
// sec. 4; Taylor & Flanagan, PRONTO 3D, SAND87-1912 (1989), sec. 5): no stiffness, so its answer
// cannot depend on one.
//
// At t_n, before the velocity update: every slave node and the rigid body are moved to t_{n+1}
// with all the other forces (the predictor); a slave node i that would then lie behind its
// nearest rigid face by d_i (within the face's depth limit) takes a normal impulse lambda_i that
// puts it back onto the face, and the rigid body takes the opposite impulses. With b_i = [n_i;
// r_i x n_i] (normal and moment arm about the body's centre) and W = diag(1/M, I^-1) (masked by
// the body's free motions), the gaps close when
//     lambda_i / m_i + b_i . W Lambda = d_i / dt,   Lambda = sum_j lambda_j b_j,
// so (1 + S W) Lambda = sum_i m_i b_i d_i / dt with S = sum_i m_i b_i b_i^T, a 6 x 6 system for
// any number of nodes; nodes whose lambda comes out negative (pulled) leave the active set and
// the system is solved again. Friction: a tangential impulse that stops the node's relative
// tangential velocity, capped by mu lambda_i (Coulomb), with the body's motion of the normal
// solve. The impulses enter s.f_contact as forces lambda / dt_v at t_n (on the slave node, and
// minus it on the face's nodes, shared by the foot point's weights), so momentum is exchanged
// exactly between the node and the body and the usual leapfrog applies them.
#pragma once

#include "model/data/state.hpp"

namespace blunt {

// Every pair with method = kinematic: those against a rigid part in pair order, then those
// between two deformable parts in one system (kinematic_deformable.hpp). dt_before + dt_after: half
// the last step and half the coming one (as update_velocities); nothing happens when dt_after = 0.
void apply_kinematic_contacts(const Model& m, SolverState& s, real dt_before, real dt_after);

} // namespace blunt
