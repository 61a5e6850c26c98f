// The explicit table of material laws and their parameter declarations, and the law factory.
// Parameter ranges and defaults follow LS-DYNA where it has them (MAT_003: ETAN, BETA, SRC blank
// = 0; MAT_077_H: C20, C02, C11 blank = 0; MAT_077_O: unused terms MU_p = 0); see each law's
// header for the physics.
#include "model/materials/law_registry.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

namespace blunt {

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

struct Range {
  double min, max;
  bool min_inclusive, max_inclusive;
};
constexpr Range any{-inf, inf, true, true};
constexpr Range positive{0, inf, false, true};
constexpr Range non_negative{0, inf, true, true};
constexpr Range unit_interval{0, 1, true, true};
constexpr Range poisson{-1, 0.5, false, false};      // (-1, 0.5)
constexpr Range poisson_rubber{0, 0.5, true, false}; // [0, 0.5)
constexpr std::optional<double> required = std::nullopt;

constexpr ParamSpec param(std::string_view name, Dimension d, Range r,
                          std::optional<double> default_value, std::string_view description) {
  return {name, d, r.min, r.max, r.min_inclusive, r.max_inclusive, default_value, description};
}

constexpr ParamSpec elastic_params[] = {
    param("E", dim::pressure, positive, required, "Young's modulus"),
    param("nu", dim::none, poisson, required, "Poisson's ratio"),
};

constexpr ParamSpec mooney_rivlin_params[] = {
    param("nu", dim::none, poisson_rubber, required,
          "Poisson's ratio; sets K = 2 G0 (1 + nu) / (3 (1 - 2 nu)), G0 = 2 (C10 + C01)"),
    param("C10", dim::pressure, any, required, "coefficient of (Ibar1 - 3); C10 + C01 > 0"),
    param("C01", dim::pressure, any, required, "coefficient of (Ibar2 - 3)"),
    param("C20", dim::pressure, any, 0.0, "coefficient of (Ibar1 - 3)^2"),
    param("C02", dim::pressure, any, 0.0, "coefficient of (Ibar2 - 3)^2"),
    param("C11", dim::pressure, any, 0.0, "coefficient of (Ibar1 - 3)(Ibar2 - 3)"),
};

constexpr ParamSpec ogden_params[] = {
    param("nu", dim::none, poisson_rubber, required,
          "Poisson's ratio; sets K = 2 G0 (1 + nu) / (3 (1 - 2 nu)), G0 = sum_p mu_p alpha_p / 2"),
    param("mu1", dim::pressure, any, required,
          "Ogden term 1 modulus; G0 = (mu1 alpha1 + mu2 alpha2 + mu3 alpha3) / 2 > 0"),
    param("alpha1", dim::none, any, 2.0, "Ogden term 1 exponent (non-zero)"),
    param("mu2", dim::pressure, any, 0.0, "Ogden term 2 modulus; 0: no second term"),
    param("alpha2", dim::none, any, 2.0, "Ogden term 2 exponent (non-zero if mu2 is)"),
    param("mu3", dim::pressure, any, 0.0, "Ogden term 3 modulus; 0: no third term"),
    param("alpha3", dim::none, any, 2.0, "Ogden term 3 exponent (non-zero if mu3 is)"),
};

constexpr ParamSpec plastic_kinematic_params[] = {
    param("E", dim::pressure, positive, required, "Young's modulus"),
    param("nu", dim::none, poisson, required, "Poisson's ratio"),
    param("sigma_y", dim::pressure, positive, required, "initial yield stress"),
    param("E_t", dim::pressure, non_negative, 0.0,
          "tangent modulus after yield (uniaxial); must be smaller than E"),
    param("beta", dim::none, unit_interval, 0.0, "hardening parameter: 0 kinematic, 1 isotropic"),
    param("C", dim::rate, non_negative, 0.0,
          "Cowper-Symonds strain-rate constant; 0: no rate effect"),
    param("P", dim::none, positive, 1.0, "Cowper-Symonds exponent"),
};

template <class Base>
AnyLaw with_prony(const typename Base::Params& p, std::span<const PronyTerm> prony) {
  std::array<PronyTerm, Viscoelastic<Base>::max_terms> kept{};
  std::size_t n = 0;
  for (const PronyTerm& t : prony) {
    if (t.G == 0) continue; // contributes nothing
    if (n == kept.size())
      throw std::invalid_argument("at most 6 Prony terms (G1..G6, beta1..beta6) are supported.");
    kept[n++] = t;
  }
  if (n == 0) return Base(p);
  return Viscoelastic<Base>(p, std::span<const PronyTerm>(kept.data(), n));
}

AnyLaw build_elastic(const LawArguments& a) {
  return with_prony<ElasticLaw>({.density = a.density, .E = a["E"], .nu = a["nu"]}, a.prony);
}

AnyLaw build_mooney_rivlin(const LawArguments& a) {
  return with_prony<MooneyRivlinLaw>({.density = a.density,
                                      .nu = a["nu"],
                                      .C10 = a["C10"],
                                      .C01 = a["C01"],
                                      .C20 = a["C20"],
                                      .C02 = a["C02"],
                                      .C11 = a["C11"]},
                                     a.prony);
}

AnyLaw build_ogden(const LawArguments& a) {
  return with_prony<OgdenLaw>({.density = a.density,
                               .nu = a["nu"],
                               .mu1 = a["mu1"],
                               .mu2 = a["mu2"],
                               .mu3 = a["mu3"],
                               .alpha1 = a["alpha1"],
                               .alpha2 = a["alpha2"],
                               .alpha3 = a["alpha3"]},
                              a.prony);
}

AnyLaw build_plastic_kinematic(const LawArguments& a) {
  return PlasticKinematicLaw({.density = a.density,
                              .E = a["E"],
                              .nu = a["nu"],
                              .sigma_y = a["sigma_y"],
                              .E_t = a["E_t"],
                              .beta = a["beta"],
                              .C = a["C"],
                              .P = a["P"]});
}

AnyLaw build_rigid(const LawArguments&) {
  throw std::invalid_argument("law 'rigid' has no deformable law: rigid parts are handled by "
                              "the solver as rigid bodies.");
}

constexpr std::span<const ParamSpec> no_params{};

constexpr LawDescription catalogue[] = {
    {"elastic", "isotropic elasticity: compressible decoupled neo-Hookean solid",
     "LS-DYNA *MAT_001 ELASTIC (same at small strain); Holzapfel 2000 ch. 6", elastic_params, true,
     build_elastic},
    {"mooney_rivlin",
     "second-order polynomial (Mooney-Rivlin) hyperelasticity, nearly incompressible",
     "LS-DYNA *MAT_077_H HYPERELASTIC_RUBBER with given Cij", mooney_rivlin_params, true,
     build_mooney_rivlin},
    {"ogden", "Ogden hyperelasticity in principal stretches, up to 3 terms, nearly incompressible",
     "LS-DYNA *MAT_077_O OGDEN_RUBBER with given MU_p, ALPHA_p; Ogden 1972", ogden_params, true,
     build_ogden},
    {"plastic_kinematic",
     "elastic-plastic, linear mixed hardening, Cowper-Symonds rate scaling, finite strain "
     "(corotational Hencky)",
     "LS-DYNA *MAT_003 PLASTIC_KINEMATIC", plastic_kinematic_params, false,
     build_plastic_kinematic},
    {"rigid", "rigid body: only the density (or a given mass) matters", "LS-DYNA *MAT_020 RIGID",
     no_params, false, build_rigid},
};

constexpr ParamSpec prony_params[] = {
    param("G1", dim::pressure, non_negative, 0.0, "Prony term 1: shear modulus"),
    param("G2", dim::pressure, non_negative, 0.0, "Prony term 2: shear modulus"),
    param("G3", dim::pressure, non_negative, 0.0, "Prony term 3: shear modulus"),
    param("G4", dim::pressure, non_negative, 0.0, "Prony term 4: shear modulus"),
    param("G5", dim::pressure, non_negative, 0.0, "Prony term 5: shear modulus"),
    param("G6", dim::pressure, non_negative, 0.0, "Prony term 6: shear modulus"),
    param("beta1", dim::rate, non_negative, 0.0, "Prony term 1: decay constant"),
    param("beta2", dim::rate, non_negative, 0.0, "Prony term 2: decay constant"),
    param("beta3", dim::rate, non_negative, 0.0, "Prony term 3: decay constant"),
    param("beta4", dim::rate, non_negative, 0.0, "Prony term 4: decay constant"),
    param("beta5", dim::rate, non_negative, 0.0, "Prony term 5: decay constant"),
    param("beta6", dim::rate, non_negative, 0.0, "Prony term 6: decay constant"),
};

constexpr ParamSpec failure_params[] = {
    param("plastic_strain", dim::none, positive, required,
          "erode the element when the effective plastic strain reaches this value"),
    param("max_principal_strain", dim::none, positive, required,
          "erode the element when the largest principal log strain reaches this value"),
};

std::string name_list(std::span<const ParamSpec> specs) {
  std::string s;
  for (const ParamSpec& p : specs)
    s += (s.empty() ? "" : ", ") + std::string(p.name);
  return s.empty() ? std::string("none") : s;
}

std::string law_list() {
  std::string known;
  for (const LawDescription& l : catalogue)
    known += (known.empty() ? "" : ", ") + std::string(l.name);
  return known;
}

// Every parameter of `law`: the given value (range-checked against its declaration) or the
// default; an error for a missing required one or a key the law does not declare.
ParamValues complete_values(const LawDescription& law, const ParamValues& given) {
  const std::string prefix = "law '" + std::string(law.name) + "'";
  for (const auto& [key, v] : given)
    if (!find_param(law.params, key))
      throw std::invalid_argument(prefix + " has no parameter '" + key +
                                  "'; its parameters are: " + name_list(law.params) + ".");
  ParamValues all;
  for (const ParamSpec& spec : law.params) {
    const auto it = given.find(spec.name);
    if (it == given.end()) {
      if (!spec.default_value)
        throw std::invalid_argument(prefix + " needs parameter '" + std::string(spec.name) + "' (" +
                                    std::string(spec.description) + ").");
      all.emplace(std::string(spec.name), *spec.default_value);
      continue;
    }
    const std::string why = range_violation(spec, it->second);
    if (!why.empty()) throw std::invalid_argument(prefix + ": " + why);
    all.emplace(std::string(spec.name), it->second);
  }
  return all;
}

void check_prony(std::span<const PronyTerm> prony) {
  const ParamSpec& G = prony_params[0];    // G1: every G_i has the same range
  const ParamSpec& beta = prony_params[6]; // beta1: so has every beta_i
  for (std::size_t i = 0; i < prony.size(); ++i) {
    const std::string why = range_violation(G, prony[i].G) + range_violation(beta, prony[i].beta);
    if (!why.empty())
      throw std::invalid_argument("Prony term " + std::to_string(i + 1) + ": " + why);
  }
}

} // namespace

real LawArguments::operator[](std::string_view key) const {
  const auto it = values.find(key);
  if (it == values.end())
    throw std::logic_error("law factory asks for undeclared parameter '" + std::string(key) + "'");
  return it->second;
}

std::span<const LawDescription> law_catalogue() {
  return catalogue;
}

const LawDescription* find_law(std::string_view name) {
  for (const LawDescription& d : catalogue)
    if (d.name == name) return &d;
  return nullptr;
}

std::span<const ParamSpec> prony_param_specs() {
  return prony_params;
}

std::span<const ParamSpec> failure_param_specs() {
  return failure_params;
}

AnyLaw make_law(std::string_view name, real density, const ParamValues& values,
                std::span<const PronyTerm> prony) {
  const LawDescription* d = find_law(name);
  if (!d)
    throw std::invalid_argument("unknown material law '" + std::string(name) +
                                "'; known laws: " + law_list() + ".");
  if (!d->build) throw std::logic_error("law '" + std::string(name) + "' has no factory");
  const std::string prefix = "law '" + std::string(name) + "'";
  if (!prony.empty() && !d->accepts_prony)
    throw std::invalid_argument(prefix +
                                " takes no Prony (viscoelastic) terms; use them with 'elastic', "
                                "'mooney_rivlin' or 'ogden'.");
  const std::string density_problem = range_violation(density_param_spec, density);
  if (!density_problem.empty()) throw std::invalid_argument(prefix + ": " + density_problem);
  const ParamValues all = complete_values(*d, values);
  check_prony(prony);
  return d->build(LawArguments{density, all, prony});
}

} // namespace blunt
