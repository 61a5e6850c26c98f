// Kinematic contact between two deformable parts: the surface nodes of the pair's first part are
// held on the second part's faces by impulses, with no stiffness (the predictor-corrector of
// Taylor & Flanagan, PRONTO 3D, SAND87-1912 (1989), sec. 5, for a deformable master surface;
// Heinstein, Mello, Attaway & Laursen, CMAME 187 (2000) 621).
//
// At t_n, before the velocity update, every node of either surface is moved to t_{n+1} with all
// the other forces; a slave node i behind its nearest master face there by d_i (within the face's
// depth limit) is a constraint. Normal impulses lambda_i >= 0 give the slave node lambda_i n_i /
// m_i and the face's nodes -w_ia lambda_i n_i / m_a (foot-point weights w_ia), and should close
// every gap at t_{n+1}:
//     (dv_i - sum_a w_ia dv_a) . n_i = d_i / dt   where lambda_i > 0,   >= it where lambda_i = 0,
// a linear complementarity problem coupled through the master nodes that several slave nodes
// share. It is solved by projected Gauss-Seidel sweeps in slot order (deterministic; a single
// sweep where the meshes match node for node) to a relative residual of 1e-6 (and at least
// 1e-9 m/s), every such pair in one system, each step's sweeps starting from the force each node
// carried the step before (the warm start of iterative contact solvers: a contact held over many
// steps converges in a few sweeps). At most kinematic_sweep_cap sweeps; report.json's
// run.kinematic_contact_solves counts the solves that stopped there. A penetration a node already
// had at t_n is removed gradually (a thousandth of the face's size per step), the gap of the step's
// own motion in full. Frictionless: the liver's interfaces of seed 001 are "sliding and
// frictionless". One way: the master's nodes are not checked against the slave's faces (put the
// finer or the harder-pressed surface first).
#pragma once

#include "model/data/state.hpp"

namespace blunt {

inline constexpr int kinematic_sweep_cap = 500;

// Every pair with method kinematic between two deformable parts, solved together (a node held
// by two pairs takes both constraints at once); dt_before + dt_after as update_velocities.
void apply_deformable_kinematic_pairs(const Model& m, SolverState& s, real dt_before,
                                      real dt_after);

} // namespace blunt
