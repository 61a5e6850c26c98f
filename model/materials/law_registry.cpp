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

using namespace key_builders;

// The law, wrapped in Damage<> when damage softens it.
template <class Law> AnyLaw with_damage(const Law& law, const std::optional<DamageTerm>& damage) {
  if (!damage) return law;
  check_damage_ranges(*damage);
  if (damage->max_damage == 0) return law; // softens nothing: the undamaged law, same bits
  return Damage<Law>(law, *damage);
}

template <class Base>
AnyLaw with_prony(const typename Base::Params& p, std::span<const PronyTerm> prony,
                  const std::optional<DamageTerm>& damage) {
  std::array<PronyTerm, Viscoelastic<Base>::max_terms> kept{};
  std::size_t n = 0;
  check_prony_ranges(prony); // before the terms with G = 0 are left out
  for (const PronyTerm& t : prony) {
    if (t.G == 0) continue; // contributes nothing
    if (n == kept.size())
      throw std::invalid_argument("at most 6 Prony terms (G1..G6, beta1..beta6) are supported.");
    kept[n++] = t;
  }
  if (n == 0) return with_damage(Base(p), damage);
  return with_damage(Viscoelastic<Base>(p, std::span<const PronyTerm>(kept.data(), n)), damage);
}

AnyLaw build_elastic(const LawArguments& a) {
  return with_prony<ElasticLaw>({.density = a.density, .E = a["E"], .nu = a["nu"]}, a.prony,
                                a.damage);
}

AnyLaw build_mooney_rivlin(const LawArguments& a) {
  return with_prony<MooneyRivlinLaw>({.density = a.density,
                                      .nu = a["nu"],
                                      .C10 = a["C10"],
                                      .C01 = a["C01"],
                                      .C20 = a["C20"],
                                      .C02 = a["C02"],
                                      .C11 = a["C11"]},
                                     a.prony, a.damage);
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
                              a.prony, a.damage);
}

AnyLaw build_plastic_kinematic(const LawArguments& a) {
  return PlasticKinematicLaw({.density = a.density,
                              .E = a["E"],
                              .nu = a["nu"],
                              .sigma_y = a["sigma_y"],
                              .E_t = a["E_t"],
                              .beta = a["beta"],
                              .C = a["C"],
                              .P = a["P"],
                              .VP = a["VP"]});
}

AnyLaw build_blatz_ko_foam(const LawArguments& a) {
  return BlatzKoFoamLaw({.density = a.density, .mu = a["mu"]});
}

AnyLaw build_rigid(const LawArguments&) {
  throw std::invalid_argument("law 'rigid' has no deformable law: rigid parts are handled by "
                              "the solver as rigid bodies.");
}

constexpr std::span<const ParamSpec> no_params{};

constexpr LawDescription catalogue[] = {
    {"blatz_ko_foam", "Blatz-Ko foam: compressible hyperelastic solid of one constant, nu = 0.25",
     "Blatz & Ko 1962 (foam, f = 0); Ogden 1984 sec. 7.2", law_parameters::blatz_ko_foam, false,
     build_blatz_ko_foam},
    {"elastic", "isotropic elasticity: compressible decoupled neo-Hookean solid",
     "LS-DYNA *MAT_001 ELASTIC (same at small strain); Holzapfel 2000 ch. 6",
     law_parameters::elastic, true, build_elastic},
    {"mooney_rivlin",
     "second-order polynomial (Mooney-Rivlin) hyperelasticity, nearly incompressible",
     "LS-DYNA *MAT_077_H HYPERELASTIC_RUBBER with given Cij", law_parameters::mooney_rivlin, true,
     build_mooney_rivlin},
    {"ogden", "Ogden hyperelasticity in principal stretches, up to 3 terms, nearly incompressible",
     "LS-DYNA *MAT_077_O OGDEN_RUBBER with given MU_p, ALPHA_p; Ogden 1972", law_parameters::ogden,
     true, build_ogden},
    {"plastic_kinematic",
     "elastic-plastic, linear mixed hardening, Cowper-Symonds rate scaling, finite strain "
     "(corotational Hencky)",
     "LS-DYNA *MAT_003 PLASTIC_KINEMATIC", law_parameters::plastic_kinematic, false,
     build_plastic_kinematic},
    {"rigid", "rigid body: only the density (or a given mass) matters", "LS-DYNA *MAT_020 RIGID",
     no_params, false, build_rigid},
};

constexpr ParamSpec failure_params[] = {
    number("plastic_strain", dim::none, positive, no_default,
           "erode the element when the effective plastic strain reaches this value"),
    number("max_principal_strain", dim::none, positive, no_default,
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

// Every parameter of `law`: the given value or the default; an error for a missing required one
// or a key the law does not declare. The ranges are the law's own check (its constructor).
ParamValues complete_values(const LawDescription& law, const ParamValues& given) {
  const std::string prefix = "law '" + std::string(law.name) + "'";
  for (const auto& [key, v] : given)
    if (!find_param(law.params, key))
      throw std::invalid_argument(prefix + " has no parameter '" + key +
                                  "'; its parameters are: " + name_list(law.params) + ".");
  ParamValues all;
  for (const ParamSpec& spec : law.params) {
    const auto it = given.find(spec.name);
    if (it != given.end()) {
      all.emplace(std::string(spec.name), it->second);
    } else if (spec.default_value) {
      all.emplace(std::string(spec.name), *spec.default_value);
    } else {
      throw std::invalid_argument(prefix + " needs parameter '" + std::string(spec.name) + "' (" +
                                  std::string(spec.description) + ").");
    }
  }
  return all;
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
  return law_parameters::prony;
}

std::span<const ParamSpec> damage_param_specs() {
  return law_parameters::damage;
}

std::span<const ParamSpec> failure_param_specs() {
  return failure_params;
}

AnyLaw make_law(std::string_view name, real density, const ParamValues& values,
                std::span<const PronyTerm> prony, const std::optional<DamageTerm>& damage) {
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
  if (damage && !d->accepts_prony)
    throw std::invalid_argument(prefix +
                                " takes no damage; use it with 'elastic', 'mooney_rivlin' or "
                                "'ogden'.");
  const ParamValues all = complete_values(*d, values);
  return d->build(LawArguments{density, all, prony, damage}); // the law checks the ranges
}

} // namespace blunt
