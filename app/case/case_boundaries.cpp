// Node selections and what acts on them: [[fix]], [[initial_velocity]], [[prescribed_velocity]],
// and the [[history]] channels that refer to parts and boundaries; read through their
// declarations (app/case/case_keys_loads.cpp).
#include "app/case/case_sections.hpp"
#include "app/case/suggest.hpp"

#include <algorithm>
#include <cctype>

namespace blunt {
namespace {

const PartCase* find_part(const Case& c, const std::string& name) {
  for (const PartCase& p : c.parts)
    if (p.name == name) return &p;
  return nullptr;
}

std::string quoted_list(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names)
    s += (s.empty() ? "'" : ", '") + n + "'";
  return s.empty() ? "(none)" : s;
}

std::vector<std::string> part_names(const Case& c) {
  std::vector<std::string> names;
  for (const PartCase& p : c.parts)
    names.push_back(p.name);
  return names;
}

std::vector<std::string> boundary_names(const Case& c) {
  std::vector<std::string> names;
  for (const FixCase& f : c.fixes)
    if (!f.name.empty()) names.push_back(f.name);
  for (const VelocityCase& v : c.prescribed_velocities)
    if (!v.name.empty()) names.push_back(v.name);
  return names;
}

std::string plural(const std::string& noun) {
  return noun.ends_with("y") ? noun.substr(0, noun.size() - 1) + "ies" : noun + "s";
}

[[noreturn]] void unknown_name(TableReader& t, std::string_view key, const std::string& kind,
                               const std::string& name, const std::vector<std::string>& known,
                               const std::string& how_to_add) {
  const std::string suggestion = closest_match(name, known);
  t.fail(key, "unknown " + kind + " '" + name + "'",
         (suggestion.empty() ? "" : "did you mean '" + suggestion + "'? ") + "known " +
             plural(kind) + ": " + quoted_list(known) + "; " + how_to_add);
}

// Keys that select nodes; exactly one of them is given.
constexpr std::array<std::string_view, 3> selection_keys{"part", "box", "node_set"};

} // namespace

std::string checked_part(TableReader& t, std::string_view key, const std::string& name,
                         const Case& c) {
  if (!find_part(c, name))
    unknown_name(t, key, "part", name, part_names(c), "parts are defined by [[part]] tables");
  return name;
}

NodeSelection read_node_selection(TableReader& t, const Case& so_far) {
  int given = 0;
  for (std::string_view key : selection_keys)
    given += t.has(key) ? 1 : 0;
  const std::string how =
      "select the nodes with one of part = \"name\", box = { min = [...], max = [...] } or "
      "node_set = \"physical group of the mesh\"";
  if (given == 0) t.fail_missing("part", "no nodes selected", how);
  if (given > 1) t.fail("", "more than one node selection (part, box, node_set) given", how);

  NodeSelection s;
  if (std::optional<std::string> part = t.string("part")) {
    s.kind = NodeSelection::Kind::part;
    s.name = checked_part(t, "part", *part, so_far);
    s.where = t.where("part");
  } else if (std::optional<std::string> set = t.string("node_set")) {
    s.kind = NodeSelection::Kind::node_set;
    if (set->empty()) t.fail("node_set", "node_set is empty", how);
    s.name = *set;
    s.where = t.where("node_set");
  } else {
    std::optional<TableReader> box = t.table("box");
    box->bind(box_keys());
    s.kind = NodeSelection::Kind::box;
    s.where = t.where("box");
    const Vec3 lo = box->vec("min");
    const Vec3 hi = box->vec("max");
    for (int i = 0; i < 3; ++i)
      if (lo[i] > hi[i])
        box->fail("max", "max is below min along " + std::string(1, "xyz"[i]),
                  "swap the two corners, or fix the coordinate");
    s.box_min = lo;
    s.box_max = hi;
    box->check_unknown_keys();
  }
  return s;
}

std::array<bool, 3> read_dofs(TableReader& t) {
  const std::optional<std::vector<std::string>> dofs = t.string_list("dofs");
  if (!dofs) return {true, true, true};
  const std::string how = "list the components, e.g. dofs = [\"x\", \"z\"] (default: all three)";
  if (dofs->empty()) t.fail("dofs", "dofs is empty", how);
  std::array<bool, 3> out{false, false, false};
  for (const std::string& d : *dofs) {
    const int axis = d == "x" ? 0 : d == "y" ? 1 : d == "z" ? 2 : -1;
    if (axis < 0) t.fail("dofs", "unknown component '" + d + "'", how);
    if (out[axis]) t.fail("dofs", "component '" + d + "' is listed twice", how);
    out[axis] = true;
  }
  return out;
}

FixCase read_fix(TableReader& t, const Case& so_far) {
  t.bind(fix_keys());
  FixCase f;
  f.name = t.string("name").value_or("");
  f.nodes = read_node_selection(t, so_far);
  f.dofs = read_dofs(t);
  t.check_unknown_keys();
  return f;
}

AddedMassCase read_added_mass(TableReader& t, const Case& so_far) {
  t.bind(added_mass_keys());
  AddedMassCase a;
  a.name = t.string("name").value_or("");
  a.nodes = read_node_selection(t, so_far);
  a.mass = t.number("mass");
  t.check_unknown_keys();
  return a;
}

VelocityCase read_velocity(TableReader& t, const Case& so_far, bool prescribed) {
  t.bind(prescribed ? prescribed_velocity_keys() : initial_velocity_keys());
  VelocityCase v;
  v.name = t.string("name").value_or("");
  v.nodes = read_node_selection(t, so_far);
  v.velocity = t.vec("velocity");
  v.dofs = read_dofs(t);
  // Optional linear ramp from rest, so that a platen does not start with a shock.
  if (prescribed) v.rise_time = t.number("rise_time");
  t.check_unknown_keys();
  return v;
}

HistoryCase read_history(TableReader& t, const Case& so_far) {
  t.bind(history_keys());
  HistoryCase h;
  h.where = t.where();
  h.name = t.required_string("name", "tip");
  const bool name_ok = std::all_of(h.name.begin(), h.name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
  });
  if (!name_ok)
    t.fail("name",
           "history name '" + h.name +
               "' has characters that do not belong in a CSV "
               "column name",
           "use letters, digits, '_', '-' and '.' only, e.g. name = \"tip_node\"");

  int given = 0;
  for (std::string_view key : {"node", "part", "boundary"})
    given += t.has(key) ? 1 : 0;
  const std::string how = "record one thing: node = [x, y, z] (the nearest node), part = \"name\" "
                          "(energies, mean velocity) or boundary = \"name of a fix or "
                          "prescribed_velocity\" (reaction force)";
  if (given == 0) t.fail_missing("node", "history '" + h.name + "' records nothing", how);
  if (given > 1)
    t.fail("", "history '" + h.name + "' names more than one of node, part, boundary", how);
  if (std::optional<Vec3> point = t.optional_vec("node")) {
    h.kind = HistoryCase::Kind::node;
    h.point = *point;
  } else if (std::optional<std::string> part = t.string("part")) {
    h.kind = HistoryCase::Kind::part;
    h.target = checked_part(t, "part", *part, so_far);
  } else {
    h.kind = HistoryCase::Kind::boundary;
    h.target = t.string("boundary").value();
    const std::vector<std::string> known = boundary_names(so_far);
    if (std::find(known.begin(), known.end(), h.target) == known.end())
      unknown_name(t, "boundary", "boundary", h.target, known,
                   "a boundary is a [[fix]] or [[prescribed_velocity]] with name = \"...\"");
  }
  t.check_unknown_keys();
  return h;
}

} // namespace blunt
