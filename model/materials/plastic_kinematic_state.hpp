// The data of the plastic_kinematic law's step (plastic_kinematic_step.hpp): its constants, the
// state of one element or of W elements (R = lanes), and what the step returns.
#pragma once

#include "model/materials/tensor_arrays.hpp"

namespace blunt {

// The law's constants as the step uses them (derived from the parameters once).
struct PlasticKinematicConstants {
  double G = 0, K = 0;         // shear and bulk moduli, Pa
  double sigma_y = 0;          // initial yield stress, Pa
  double H_iso = 0, H_kin = 0; // beta E_p and (1 - beta) E_p, Pa
  double C = 0, inv_P = 1;     // Cowper-Symonds rate constant (1/s; 0: none) and 1 / P
  bool viscoplastic = false;   // VP = 1: the rate of plastic strain, solved within the step
  double inv_density = 0;      // 1 / rho0, m^3/kg
};

// The state of one element (R = double) or of W elements (R = lanes).
template <class R> struct PlasticKinematicValues {
  Sym6T<R> eps_p{};    // plastic Hencky strain, deviatoric, unrotated frame
  Sym6T<R> alpha{};    // back stress, Pa
  Sym6T<R> eps_prev{}; // Hencky strain at t_n
  R epbar{};           // effective plastic strain
};

template <class R> struct PlasticKinematicResult {
  Sym6T<R> cauchy{}; // Pa
  R wave_speed{};    // m/s
  R dissipation{};   // plastic work of the step per reference volume, J/m^3
  R stored_energy{}; // J/m^3
  R plastic_strain{};
};

} // namespace blunt
