#include "app/case/case_overrides.hpp"

#include "model/core/error.hpp"

#include <charconv>
#include <sstream>

namespace blunt {
namespace {

struct PathStep {
  std::string key;
  std::string entry; // [name] or [number] of an array of tables; empty: none
};

std::vector<PathStep> split(const CaseOverride& o, const std::string& case_path) {
  std::vector<PathStep> steps;
  std::string_view rest = o.key;
  while (!rest.empty()) {
    const std::size_t dot = rest.find('.');
    std::string_view token = rest.substr(0, dot);
    rest = dot == std::string_view::npos ? std::string_view{} : rest.substr(dot + 1);
    PathStep step;
    if (const std::size_t open = token.find('['); open != std::string_view::npos) {
      if (token.back() != ']' || open + 2 > token.size() - 1)
        throw InputError({case_path, 0, o.key},
                         "--set: '" + std::string(token) + "' is not key[name] or key[number]",
                         "write e.g. material[liver].C10 or part[2].rigid.mass");
      step.entry = std::string(token.substr(open + 1, token.size() - open - 2));
      token = token.substr(0, open);
    }
    if (token.empty())
      throw InputError({case_path, 0, o.key}, "--set: empty step in the key path",
                       "write dotted keys such as punch.speed");
    step.key = std::string(token);
    steps.push_back(std::move(step));
  }
  return steps;
}

// The entry of the array of tables `array` called `entry` (by name) or numbered `entry` (from 1).
toml::table* pick_entry(toml::array& array, const std::string& entry) {
  long number = 0;
  const auto [end, ec] = std::from_chars(entry.data(), entry.data() + entry.size(), number);
  if (ec == std::errc() && end == entry.data() + entry.size()) {
    if (number < 1 || number > static_cast<long>(array.size())) return nullptr;
    return array[static_cast<std::size_t>(number - 1)].as_table();
  }
  for (toml::node& n : array)
    if (toml::table* t = n.as_table())
      if (const auto name = (*t)["name"].value<std::string>(); name && *name == entry) return t;
  return nullptr;
}

toml::table parse_value(const CaseOverride& o) {
  try {
    toml::table t = toml::parse("v = " + o.value);
    return t;
  } catch (const toml::parse_error&) { // not a TOML value: the text itself
    toml::table t;
    t.insert("v", o.value);
    return t;
  }
}

} // namespace

CaseOverride parse_override(std::string_view key_equals_value) {
  const std::size_t eq = key_equals_value.find('=');
  if (eq == std::string_view::npos || eq == 0)
    throw InputError({"--set", 0, std::string(key_equals_value)},
                     "--set takes KEY=VALUE, got '" + std::string(key_equals_value) + "'",
                     "write e.g. --set punch.speed=\"6 m/s\"");
  return {std::string(key_equals_value.substr(0, eq)),
          std::string(key_equals_value.substr(eq + 1))};
}

void apply_overrides(toml::table& doc, const std::vector<CaseOverride>& overrides,
                     const std::string& case_path) {
  for (const CaseOverride& o : overrides) {
    const std::vector<PathStep> steps = split(o, case_path);
    toml::table* table = &doc;
    for (std::size_t k = 0; k + 1 < steps.size(); ++k) {
      const PathStep& s = steps[k];
      toml::node* child = table->get(s.key);
      if (!s.entry.empty()) {
        toml::array* array = child ? child->as_array() : nullptr;
        toml::table* entry = array ? pick_entry(*array, s.entry) : nullptr;
        if (!entry)
          throw InputError({case_path, 0, o.key},
                           "--set " + o.key + ": the case has no [[" + s.key + "]] entry '" +
                               s.entry + "'",
                           "name an entry the case file has (by its name or its number from 1)");
        table = entry;
        continue;
      }
      if (!child) child = table->insert(s.key, toml::table{}).first->second.as_table();
      if (!child || !child->is_table())
        throw InputError({case_path, 0, o.key},
                         "--set " + o.key + ": '" + s.key + "' is not a table in the case",
                         "set the value of '" + s.key + "' itself, or a key of a table");
      table = child->as_table();
    }
    const PathStep& last = steps.back();
    if (!last.entry.empty())
      throw InputError({case_path, 0, o.key}, "--set " + o.key + ": the last step picks an entry",
                       "end the path at a key, e.g. material[liver].C10");
    toml::table value = parse_value(o);
    table->insert_or_assign(last.key, std::move(*value.get("v")));
  }
}

std::string toml_value_text(const toml::node& value) {
  std::ostringstream s;
  s << toml::toml_formatter{value};
  return s.str();
}

} // namespace blunt
