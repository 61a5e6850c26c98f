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
  check_density("plastic_kinematic", p.density);
  check_ranges("plastic_kinematic", law_parameters::plastic_kinematic,
               {{"E", p.E},
                {"nu", p.nu},
                {"sigma_y", p.sigma_y},
                {"E_t", p.E_t},
                {"beta", p.beta},
                {"C", p.C},
                {"P", p.P}});
  if (!(p.E_t < p.E)) // the relation between two parameters, which no single range can say
    throw std::invalid_argument("plastic_kinematic: the tangent modulus E_t (" + pa(p.E_t) +
                                ") must be at least 0 and smaller than E (" + pa(p.E) +
                                "); the hardening branch cannot be stiffer than the elastic one.");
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
