// Coulomb friction at a contact point, elastic-slip form (as LS-DYNA's penalty contacts): the
// tangential force of the last step, projected onto the current tangent plane, is loaded by the
// tangential relative motion times the contact stiffness, then returned to the cone mu |f_n|
// (Wriggers, Computational Contact Mechanics, 2nd ed., sec. 10.3.2). The coefficient decays
// from static to dynamic with sliding speed: mu = FD + (FS - FD) exp(-DC |v_t|).
#pragma once

#include "model/data/case.hpp"

#include <cmath>

namespace blunt {

struct FrictionUpdate {
  Vec3 force = Vec3::Zero(); // tangential force on the slave node
  real slip_work = 0;        // energy dissipated by sliding in this step, J
};

inline real friction_coefficient(const FrictionCase& f, real sliding_speed) {
  return f.dynamic_coefficient +
         (f.static_coefficient - f.dynamic_coefficient) * std::exp(-f.decay * sliding_speed);
}

inline FrictionUpdate coulomb_update(const FrictionCase& f, const Vec3& previous,
                                     const Vec3& normal, const Vec3& relative_velocity, real dt,
                                     real stiffness, real normal_force) {
  FrictionUpdate u;
  if (f.static_coefficient <= 0 && f.dynamic_coefficient <= 0) return u;
  const Vec3 v_t = relative_velocity - relative_velocity.dot(normal) * normal;
  // The previous force projected onto the current tangent plane. (Rescaling it to its old size
  // would be exact for a smoothly turning normal, but gives an arbitrary direction when the
  // node moves onto a face at a large angle; the projection only ever loses stored force.)
  const Vec3 carried = previous - previous.dot(normal) * normal;
  const Vec3 trial = carried - stiffness * dt * v_t;
  const real limit = friction_coefficient(f, v_t.norm()) * normal_force;
  const real trial_norm = trial.norm();
  if (trial_norm <= limit) {
    u.force = trial;
    return u;
  }
  u.force = trial * (limit / trial_norm);
  u.slip_work = limit * (trial_norm - limit) / stiffness;
  return u;
}

} // namespace blunt
