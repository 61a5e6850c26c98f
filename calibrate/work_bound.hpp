// A measured impact checked against the physics of the set-up as modelled, before it is fitted.
//
// The impactor of mass m arrives at speed v with kinetic energy E = m v^2 / 2. If the organ
// alone stops it, that energy becomes work done on the organ, W = integral F dx over the travel.
// Up to the measured peak compression (strain eps of an organ of height h, travel eps h) with a
// force never above the measured peak F, W <= F eps h. So E > F eps h means the organ as modelled
// could not have stopped the impactor with that force at that strain: the test then is not the
// set-up as modelled. (Sparks et al. 2007, HL1: 23.4 kg at 4.3 m/s is 216 J, while 2580 N x 0.39
// x 146 mm = 147 J.) The bound is generous (a real force rises from zero), so a case that passes
// it may still be inconsistent, but one that fails it certainly is.
//
// Each of three assumptions would reconcile a failing case, and the check says how far each
// would have to go: the impactor was arrested (a stop, or the rig, took E - F eps h), the organ
// was taller than modelled (h >= E / (F eps)), or the measured force is not the force on the
// organ (the plate's acceleration, another load cell: F >= E / (eps h)).
#pragma once

#include <string>

namespace blunt::calibrate {

struct ImpactMeasurement {
  double impactor_mass = 0; // kg
  double speed = 0;         // m/s at contact
  double peak_force = 0;    // N, measured
  double peak_strain = 0;   // measured peak compression / initial height (fraction)
  double height = 0;        // m, the organ's initial height as modelled
};

struct WorkBoundCheck {
  double energy = 0;     // J, m v^2 / 2
  double work_bound = 0; // J, F eps h
  double ratio = 0;      // energy / work_bound; > 1: inconsistent
  bool consistent = true;
  double energy_not_absorbed = 0; // J, E - W: what an arrest would have to take
  double height_needed = 0;       // m, E / (F eps)
  double force_needed = 0;        // N, E / (eps h)
  std::string reason;             // one sentence; empty when consistent
};

WorkBoundCheck check_work_bound(const ImpactMeasurement& m);

} // namespace blunt::calibrate
