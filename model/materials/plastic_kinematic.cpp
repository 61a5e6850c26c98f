// Parameter checks, derived constants and the scalar update of PlasticKinematicLaw (see
// plastic_kinematic.hpp). Compiled with -ffp-contract=off (model/CMakeLists.txt), as the batch
// kernels are, so that its update and the lane-wise one round alike.
#include "model/materials/plastic_kinematic.hpp"

#include "model/materials/plastic_kinematic_step.hpp"
#include "model/materials/scalar_ops.hpp"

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
                {"P", p.P},
                {"VP", p.VP}});
  if (p.VP != 0 && p.VP != 1)
    throw std::invalid_argument("plastic_kinematic: VP is 0 (the yield stress scaled by the total "
                                "strain rate) or 1 (viscoplastic), not " +
                                std::to_string(p.VP) + ".");
  if (!(p.E_t < p.E)) // the relation between two parameters, which no single range can say
    throw std::invalid_argument("plastic_kinematic: the tangent modulus E_t (" + pa(p.E_t) +
                                ") must be at least 0 and smaller than E (" + pa(p.E) +
                                "); the hardening branch cannot be stiffer than the elastic one.");
  PlasticKinematicConstants& k = constants_;
  k.G = p.E / (2 * (1 + p.nu));
  k.K = p.E / (3 * (1 - 2 * p.nu));
  k.sigma_y = p.sigma_y;
  E_p_ = p.E * p.E_t / (p.E - p.E_t);
  k.H_iso = p.beta * E_p_;
  k.H_kin = (1 - p.beta) * E_p_;
  k.C = p.C;
  k.inv_P = 1 / p.P;
  k.viscoplastic = p.VP == 1;
  k.inv_density = 1 / p.density;
  c_ref_ = std::sqrt((k.K + 4.0 / 3.0 * k.G) / p.density);
}

void PlasticKinematicLaw::update(const LawInput& in, State& s, LawOutput& out) const {
  const Full9<real> F{in.F(0, 0), in.F(0, 1), in.F(0, 2), in.F(1, 0), in.F(1, 1),
                      in.F(1, 2), in.F(2, 0), in.F(2, 1), in.F(2, 2)};
  PlasticKinematicResult<real> r;
  plastic_kinematic_step<ScalarOps>(constants_, F, in.J_vol, in.dt, s, r);
  const Sym6T<real>& c = r.cauchy;
  out.cauchy << c[0], c[5], c[4], c[5], c[1], c[3], c[4], c[3], c[2];
  out.wave_speed = r.wave_speed;
  out.stored_energy = r.stored_energy;
  out.plastic_strain = r.plastic_strain;
  out.dissipation_increment = r.dissipation;
}

} // namespace blunt
