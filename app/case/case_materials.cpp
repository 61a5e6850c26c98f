// [[material]]: name, law, density, the law's parameters (declared by the registry), an optional
// Prony series (viscoelastic = { G1, beta1, G2, beta2, ... }) and an optional failure criterion.
#include "app/case/case_sections.hpp"
#include "app/case/suggest.hpp"
#include "model/materials/law_registry.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace blunt {
namespace {

std::vector<std::string> law_names() {
  std::vector<std::string> names;
  for (const LawDescription& law : law_catalogue())
    names.emplace_back(law.name);
  return names;
}

const LawDescription& resolve_law(TableReader& t, const std::string& name) {
  if (const LawDescription* law = find_law(name)) return *law;
  const std::vector<std::string> names = law_names();
  const std::string suggestion = closest_match(name, names);
  std::string known;
  for (const std::string& n : names)
    known += (known.empty() ? "" : ", ") + n;
  t.fail("law", "unknown material law '" + name + "'",
         (suggestion.empty() ? "" : "did you mean '" + suggestion + "'? ") +
             "known laws: " + known + "; `blunt help materials` lists their parameters");
}

// viscoelastic = { G1 = "0.631 kPa", beta1 = "0.28e-3 1/s", G2 = ..., beta2 = ... }. A term is
// used when either of its keys is given, and then both are required: a forgotten beta_i would
// otherwise default to 0 and silently turn a relaxing term into a permanent stiffness. A term's
// yield_i (its arm's yield stress) is optional, but only on a term that is given.
std::vector<PronyTerm> read_prony(TableReader& v) {
  v.bind(prony_param_specs());
  std::vector<PronyTerm> terms;
  const std::span<const ParamSpec> specs = prony_param_specs();
  for (int i = 1;; ++i) {
    const std::string gi = "G" + std::to_string(i), bi = "beta" + std::to_string(i);
    const ParamSpec* g_spec = find_param(specs, gi);
    const ParamSpec* b_spec = find_param(specs, bi);
    if (!g_spec || !b_spec) break;
    const std::string yi = "yield" + std::to_string(i);
    const bool has_g = v.has(gi), has_b = v.has(bi);
    if (!has_g && !has_b) {
      if (v.has(yi))
        v.fail(yi,
               "Prony term " + std::to_string(i) + " has a yield stress but no " + gi + " and " +
                   bi,
               "give the arm that yields: " + gi + " = \"50 kPa\", " + bi + " = \"0 1/s\", " + yi +
                   " = \"10 kPa\"");
      continue;
    }
    if (!has_g)
      v.fail_missing(gi, "Prony term " + std::to_string(i) + " has " + bi + " but no " + gi,
                     "add " + gi + " = \"0.631 kPa\"");
    if (!has_b)
      v.fail_missing(bi, "Prony term " + std::to_string(i) + " has " + gi + " but no " + bi,
                     "add " + bi + " = \"100 1/s\"");
    const ParamSpec* y_spec = find_param(specs, yi);
    terms.push_back(PronyTerm{v.param(*g_spec), v.param(*b_spec), v.param(*y_spec)});
  }
  v.check_unknown_keys();
  if (terms.empty())
    v.fail_missing("G1", "the viscoelastic table has no Prony term",
                   "write viscoelastic = { G1 = \"0.631 kPa\", beta1 = \"100 1/s\" }, "
                   "numbering further terms 2, 3, ...");
  return terms;
}

// damage = { onset_strain = 0.2, max_damage = 0.5, saturation_strain = 0.1 }; absent keys take
// their declared defaults (max_damage = 0: no softening, so `--set` can switch it on alone).
DamageTerm read_damage(TableReader& d) {
  d.bind(damage_param_specs());
  DamageTerm term;
  term.onset_strain = d.number("onset_strain");
  term.max_damage = d.number("max_damage");
  term.saturation_strain = d.number("saturation_strain");
  d.check_unknown_keys();
  return term;
}

// failure = { plastic_strain = 0.02 } or { max_principal_strain = 0.3 }: exactly one.
FailureCriterion read_failure(TableReader& f) {
  f.bind(failure_param_specs());
  FailureCriterion criterion;
  std::string chosen;
  for (const ParamSpec& spec : failure_param_specs()) {
    if (!f.has(spec.name)) continue;
    if (!chosen.empty())
      f.fail(spec.name,
             "a failure table takes one criterion, got '" + chosen + "' and '" +
                 std::string(spec.name) + "'",
             "keep one of them");
    chosen = spec.name;
    criterion.threshold = f.param(spec);
    criterion.kind = spec.name == "plastic_strain" ? FailureCriterion::Kind::plastic_strain
                                                   : FailureCriterion::Kind::max_principal_strain;
  }
  f.check_unknown_keys();
  if (chosen.empty())
    f.fail("", "the failure table names no criterion",
           "write failure = { plastic_strain = 0.02 } or failure = { max_principal_strain = 0.3 }");
  return criterion;
}

// The ranges of the law's parameters (each law checks its own declarations) and the relations
// between them (E_t < E, C10 + C01 > 0, ...) are checked by building the law; building it here
// gives the error the file and line: the parameter's, or the material's for a relation.
void check_law_builds(TableReader& t, const MaterialCase& m) {
  try {
    (void)make_law(m.law, m.density, m.params, m.prony, m.damage);
  } catch (const ParamRangeError& e) { // one parameter out of its declared range: its line
    const ParamSpec& spec = t.spec(e.key);
    t.fail(e.key, e.what(),
           "give " + std::string(spec.name) + " (" + std::string(spec.description) +
               ") a value in " + range_text(spec) +
               (spec.dimension == dim::none ? std::string() : " " + si_unit_name(spec.dimension)) +
               "; `blunt help materials` lists each law's parameters and ranges");
  } catch (const std::invalid_argument& e) {
    t.fail("", e.what(),
           "change the parameters of material '" + m.name +
               "'; `blunt help materials` lists each law's parameters and ranges");
  }
}

} // namespace

MaterialCase read_material(TableReader& t) {
  t.bind(material_keys()); // and below, the law's own parameters
  MaterialCase m;
  m.where = t.where();
  m.name = t.required_string("name", "liver");
  m.law = t.required_string("law", "elastic");
  const LawDescription& law = resolve_law(t, m.law);
  t.bind(law.params);
  const bool rigid = m.law == "rigid";

  m.density = t.number("density");
  for (const ParamSpec& spec : law.params) {
    if (spec.name == "density") continue; // read above: every law has one
    m.params.emplace(std::string(spec.name), t.param_unranged(spec)); // ranges: the law
  }
  if (law.accepts_prony) {
    if (std::optional<TableReader> v = t.table("viscoelastic")) m.prony = read_prony(*v);
  } else if (t.contains("viscoelastic")) {
    t.fail(
        "viscoelastic", "law '" + m.law + "' takes no viscoelastic (Prony) terms",
        "use a hyperelastic law (elastic, mooney_rivlin or ogden; see `blunt help materials`) or "
        "remove viscoelastic");
  }
  if (law.accepts_prony) {
    if (std::optional<TableReader> d = t.table("damage")) m.damage = read_damage(*d);
  } else if (t.contains("damage")) {
    t.fail("damage", "law '" + m.law + "' takes no damage",
           "use a hyperelastic law (elastic, mooney_rivlin or ogden) or remove damage");
  }
  if (!rigid) {
    if (std::optional<TableReader> f = t.table("failure")) m.failure = read_failure(*f);
  } else if (t.contains("failure")) {
    t.fail("failure", "a rigid material cannot fail", "remove failure from this material");
  }
  t.check_unknown_keys();
  if (!rigid) check_law_builds(t, m);
  return m;
}

} // namespace blunt
