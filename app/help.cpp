#include "app/help.hpp"

#include "model/materials/law_registry.hpp"

#include <algorithm>
#include <cstdio>
#include <string>

namespace blunt {
namespace {

std::string default_text(const ParamSpec& s) {
  if (!s.default_value) return "required";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", *s.default_value);
  return buffer;
}

std::string unit_text(const ParamSpec& s) {
  return s.dimension == dim::none ? std::string("-") : si_unit_name(s.dimension);
}

// One aligned row per parameter: key, unit, range, default, description.
void print_specs(std::ostream& out, std::span<const ParamSpec> specs) {
  std::size_t name_w = 4, unit_w = 4, range_w = 5, default_w = 7;
  for (const ParamSpec& s : specs) {
    name_w = std::max(name_w, s.name.size());
    unit_w = std::max(unit_w, unit_text(s).size());
    range_w = std::max(range_w, range_text(s).size());
    default_w = std::max(default_w, default_text(s).size());
  }
  const auto pad = [](std::string s, std::size_t w) {
    return s.append(w - std::min(w, s.size()), ' ');
  };
  out << "    " << pad("key", name_w) << "  " << pad("unit", unit_w) << "  "
      << pad("range", range_w) << "  " << pad("default", default_w) << "  description\n";
  for (const ParamSpec& s : specs)
    out << "    " << pad(std::string(s.name), name_w) << "  " << pad(unit_text(s), unit_w) << "  "
        << pad(range_text(s), range_w) << "  " << pad(default_text(s), default_w) << "  "
        << s.description << '\n';
}

} // namespace

void print_materials_help(std::ostream& out) {
  out << "Material laws for [[material]] tables (law = \"name\"). Every material also takes\n"
         "name (required) and density (required, kg/m^3, > 0). Values are SI numbers or\n"
         "strings with units, e.g. E = \"11.5 GPa\", density = \"1.06 g/cm^3\".\n";
  for (const LawDescription& law : law_catalogue()) {
    out << '\n' << law.name << ": " << law.summary << '\n';
    if (!law.source.empty()) out << "  (" << law.source << ")\n";
    if (law.params.empty())
      out << "  no parameters besides density\n";
    else
      print_specs(out, law.params);
    if (law.accepts_prony)
      out << "  takes viscoelastic = { G1 = ..., beta1 = ..., ... } (see below)\n";
  }
  out << "\nviscoelastic = { ... }: Prony terms over a hyperelastic law (each term needs both "
         "its G and its beta)\n";
  print_specs(out, prony_param_specs());
  out << "\nfailure = { ... }: erosion criterion of any deformable law (give exactly one key)\n";
  print_specs(out, failure_param_specs());
}

} // namespace blunt
