// Parameter checks and derived constants of PlasticKinematicLaw (see plastic_kinematic.hpp).
#include "model/materials/plastic_kinematic.hpp"

#include <cstdio>
#include <stdexcept>
#include <string>

namespace blunt {

namespace {

std::string pa(real v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g Pa", v);
  return buf;
}

} // namespace

PlasticKinematicLaw::PlasticKinematicLaw(const Params& p) : params_(p) {
  if (!(p.density > 0)) throw std::invalid_argument("plastic_kinematic: density must be positive.");
  if (!(p.E > 0)) throw std::invalid_argument("plastic_kinematic: E must be positive.");
  if (!(p.nu > -1 && p.nu < 0.5))
    throw std::invalid_argument("plastic_kinematic: nu must lie in (-1, 0.5).");
  if (!(p.sigma_y > 0)) throw std::invalid_argument("plastic_kinematic: sigma_y must be positive.");
  if (!(p.E_t >= 0 && p.E_t < p.E))
    throw std::invalid_argument("plastic_kinematic: the tangent modulus E_t (" + pa(p.E_t) +
                                ") must be at least 0 and smaller than E (" + pa(p.E) +
                                "); the hardening branch cannot be stiffer than the elastic one.");
  if (!(p.beta >= 0 && p.beta <= 1))
    throw std::invalid_argument("plastic_kinematic: beta must lie in [0, 1] (0 kinematic, 1 "
                                "isotropic hardening).");
  if (!(p.C >= 0))
    throw std::invalid_argument("plastic_kinematic: Cowper-Symonds C must be >= 0 (0: no rate "
                                "effect).");
  if (!(p.P > 0)) throw std::invalid_argument("plastic_kinematic: Cowper-Symonds P must be > 0.");
  G_ = p.E / (2 * (1 + p.nu));
  K_ = p.E / (3 * (1 - 2 * p.nu));
  E_p_ = p.E * p.E_t / (p.E - p.E_t);
  H_iso_ = p.beta * E_p_;
  H_kin_ = (1 - p.beta) * E_p_;
  inv_P_ = 1 / p.P;
  inv_density_ = 1 / p.density;
  c_ref_ = std::sqrt((K_ + 4.0 / 3.0 * G_) / p.density);
}

} // namespace blunt
