// [injury]: what the run's injury assessment looks at (model/data/injury_case.hpp), read through
// its declarations (app/case/case_keys_injury.cpp).
//
//   [injury]
//   organ = "liver"
//   strain_threshold = 0.3                 # default, seed 001
//   strain_measure = "log"                 # log | green | engineering
//   averaging_radius = "10 mm"             # default; 0: each element's own strain
//   averaging_weight = "sphere"            # sphere | bell
//   min_injured_volume = "100 mm^3"        # guarded criterion; default 0
//   fracture_parts = ["rib_*_cortical"]    # default: parts failing by plastic strain
//   nearest_parts = ["rib_*"]              # default: the fracture parts
#include "app/case/case_sections.hpp"

#include <algorithm>
#include <fnmatch.h>

namespace blunt {
namespace {

// Shell-style patterns: "rib_*_cortical", "rib_R?_*" (POSIX fnmatch).
bool matches(const std::string& pattern, const std::string& name) {
  return fnmatch(pattern.c_str(), name.c_str(), 0) == 0;
}

// The parts a list of names and name* patterns selects, in case order; each entry must select
// at least one part other than the organ.
std::vector<std::string> selected_parts(TableReader& t, std::string_view key,
                                        const std::vector<std::string>& patterns, const Case& c,
                                        const std::string& organ) {
  std::vector<std::string> parts;
  for (const std::string& pattern : patterns) {
    bool any = false;
    for (const PartCase& p : c.parts)
      if (p.name != organ && matches(pattern, p.name)) {
        any = true;
        if (std::find(parts.begin(), parts.end(), p.name) == parts.end()) parts.push_back(p.name);
      }
    if (!any) {
      if (pattern.find_first_of("*?[") != std::string::npos)
        t.fail(key, "no part other than the organ matches '" + pattern + "'",
               "check the prefix against the [[part]] names");
      checked_part(t, key, pattern, c); // the did-you-mean error for an unknown name
      t.fail(key, "'" + pattern + "' is the organ itself", "name the bones around it");
    }
  }
  return parts;
}

bool fails_by_plastic_strain(const Case& c, const PartCase& p) {
  for (const MaterialCase& m : c.materials)
    if (m.name == p.material) return m.failure.kind == FailureCriterion::Kind::plastic_strain;
  return false;
}

} // namespace

InjuryCase read_injury(TableReader& t, const Case& so_far) {
  t.bind(injury_keys());
  InjuryCase s;
  s.organ = checked_part(t, "organ", t.required_string("organ", "liver"), so_far);
  for (const PartCase& p : so_far.parts)
    if (p.name == s.organ)
      for (const MaterialCase& m : so_far.materials)
        if (m.name == p.material && m.law == "rigid")
          t.fail("organ",
                 "the organ '" + s.organ + "' is rigid (material '" + m.name +
                     "'): a rigid part has no strain or pressure to judge",
                 "name the deformable part whose injury is asked");
  s.strain_threshold = t.number("strain_threshold");
  s.element_strain_threshold = t.number("element_strain_threshold");
  const std::string measure = t.choice("strain_measure", "strain measure");
  s.measure = measure == "green"         ? StrainMeasure::green
              : measure == "engineering" ? StrainMeasure::engineering
                                         : StrainMeasure::log;
  s.averaging_radius = t.number("averaging_radius");
  s.averaging_weight = t.choice("averaging_weight", "averaging weight") == "bell"
                           ? AveragingWeight::bell
                           : AveragingWeight::sphere;
  s.min_injured_volume = t.number("min_injured_volume");
  s.min_injured_volume_where = t.where("min_injured_volume");
  if (const auto listed = t.string_list("fracture_parts"))
    s.fracture_parts = selected_parts(t, "fracture_parts", *listed, so_far, s.organ);
  else
    for (const PartCase& p : so_far.parts)
      if (p.name != s.organ && fails_by_plastic_strain(so_far, p))
        s.fracture_parts.push_back(p.name);
  if (const auto listed = t.string_list("nearest_parts"))
    s.nearest_parts = selected_parts(t, "nearest_parts", *listed, so_far, s.organ);
  else
    s.nearest_parts = s.fracture_parts;
  s.contact_filter_cfc = t.number("contact_filter");
  s.pressure_p50 = t.number("pressure_p50");
  s.pressure_slope = t.optional_number("pressure_slope");
  t.check_unknown_keys();
  return s;
}

} // namespace blunt
