// The catalogue of material laws by case-file name, the single declaration of every law
// parameter (name, dimension, range, default, one-line description), and the factory that turns
// validated parameter values into a law value.
//
// Case-file names: "elastic", "mooney_rivlin", "ogden", "plastic_kinematic", "rigid". `density` is
// a common key handled by the parser and is not in the parameter lists. Prony terms (`G1`..`G6`,
// `beta1`..`beta6`) compose over the hyperelastic laws; failure keys (`plastic_strain`,
// `max_principal_strain`) belong to any deformable law.
#pragma once

#include "model/core/param_spec.hpp"
#include "model/materials/law_list.hpp"
#include "model/materials/prony_term.hpp"

#include <limits>
#include <optional>
#include <span>
#include <string_view>
#include <variant>

namespace blunt {

// AnyLaw, the variant of every law: model/materials/law_list.hpp.

// What a law's factory receives from make_law: the density and every parameter of the law,
// each inside its declared range, defaults filled in.
struct LawArguments {
  real density;
  const ParamValues& values;
  std::span<const PronyTerm> prony;        // empty unless the law accepts Prony terms
  const std::optional<DamageTerm>& damage; // empty unless the law accepts damage

  // The value of a declared parameter; std::logic_error for a key the law does not declare
  // (a bug in the catalogue row, not an input error).
  real operator[](std::string_view key) const;
};

struct LawDescription {
  std::string_view name;    // case-file name
  std::string_view summary; // one line
  std::string_view source;  // paper / LS-DYNA equivalent
  std::span<const ParamSpec> params;
  bool accepts_prony = false; // may carry Prony terms and damage (hyperelastic laws)
  // Builds the law from its arguments; each row names its own, so a catalogued law cannot be
  // built as another one. Throws std::invalid_argument for cross-parameter violations.
  AnyLaw (*build)(const LawArguments&) = nullptr;
};

// Every law, in the order `blunt help materials` lists them.
std::span<const LawDescription> law_catalogue();

// nullptr when no law has that name.
const LawDescription* find_law(std::string_view name);

// "G1".."G6" (pressure, >= 0, default 0) and "beta1".."beta6" (rate, >= 0, default 0).
std::span<const ParamSpec> prony_param_specs();

// "onset_strain", "max_damage", "saturation_strain" (dimensionless): damage = { ... }.
std::span<const ParamSpec> damage_param_specs();

// "plastic_strain" and "max_principal_strain" (dimensionless, > 0). These keys are alternatives:
// a material gives at most one of them, or none; there is no default threshold.
std::span<const ParamSpec> failure_param_specs();

// Builds the law `name` from SI values keyed by ParamSpec::name (missing optional keys take their
// defaults). `prony` non-empty wraps a hyperelastic law in Viscoelastic<>, `damage` (checked
// against its declarations; max_damage = 0 adds nothing) wraps that in Damage<>. Throws
// std::invalid_argument with one clear sentence for an unknown law or key, a missing or
// out-of-range value (ParamRangeError naming the key: each law's constructor checks its
// declarations, the one range check of law parameters), a cross-parameter violation (E_t >= E, C10
// + C01 <= 0, an Ogden G0 <= 0 or alpha_p = 0 on a term with mu_p != 0), Prony terms on a law that
// takes none, or "rigid" (a rigid body, handled by the solver, has no law value); the caller adds
// the file and line.
AnyLaw make_law(std::string_view name, real density, const ParamValues& values,
                std::span<const PronyTerm> prony,
                const std::optional<DamageTerm>& damage = std::nullopt);

} // namespace blunt
