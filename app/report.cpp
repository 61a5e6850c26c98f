#include "app/report.hpp"

#include "app/run_settings.hpp"
#include "app/sha256.hpp"
#include "blunt_version.hpp"
#include "model/materials/law_registry.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace blunt {
namespace {

using json = nlohmann::ordered_json;

json vec(const Vec3& v) {
  return json::array({v.x(), v.y(), v.z()});
}
json flags(const std::array<bool, 3>& f) {
  return json::array({f[0], f[1], f[2]});
}

json value_with_unit(double value, Dimension d) {
  return {{"value", value}, {"unit", si_unit_name(d)}};
}

json vector_with_unit(const Vec3& v, Dimension d) {
  return {{"value", vec(v)}, {"unit", si_unit_name(d)}};
}

// One declared parameter: value, SI unit, range, default and the one-line description.
json spec_echo(const ParamSpec& spec, double value) {
  json j = value_with_unit(value, spec.dimension);
  j["description"] = std::string(spec.description);
  j["range"] = range_text(spec);
  if (spec.default_value) j["default"] = *spec.default_value;
  return j;
}

const ParamSpec* find_in(std::span<const ParamSpec> specs, std::string_view name) {
  const auto it =
      std::find_if(specs.begin(), specs.end(), [&](const ParamSpec& s) { return s.name == name; });
  return it == specs.end() ? nullptr : &*it;
}

json material_echo(const MaterialCase& m) {
  json j{{"name", m.name},
         {"law", m.law},
         {"density",
          {{"value", m.density},
           {"unit", si_unit_name(dim::density)},
           {"description", "mass density in the reference state"}}}};
  json params = json::object();
  if (const LawDescription* law = find_law(m.law)) {
    j["law_summary"] = std::string(law->summary);
    j["law_source"] = std::string(law->source);
    for (const ParamSpec& spec : law->params) {
      const auto it = m.params.find(spec.name);
      if (it != m.params.end()) params[std::string(spec.name)] = spec_echo(spec, it->second);
    }
  }
  j["parameters"] = params;
  json terms = json::array();
  for (std::size_t i = 0; i < m.prony.size(); ++i) {
    const std::string n = std::to_string(i + 1);
    const ParamSpec* g = find_in(prony_param_specs(), "G" + n);
    const ParamSpec* b = find_in(prony_param_specs(), "beta" + n);
    terms.push_back(
        {{"G" + n, g ? spec_echo(*g, m.prony[i].G) : value_with_unit(m.prony[i].G, dim::pressure)},
         {"beta" + n,
          b ? spec_echo(*b, m.prony[i].beta) : value_with_unit(m.prony[i].beta, dim::rate)}});
  }
  if (!terms.empty()) j["viscoelastic"] = terms;
  if (m.failure.active()) {
    const std::string criterion = m.failure.kind == FailureCriterion::Kind::plastic_strain
                                      ? "plastic_strain"
                                      : "max_principal_strain";
    const ParamSpec* spec = find_in(failure_param_specs(), criterion);
    j["failure"] = {{"criterion", criterion},
                    {"threshold", spec ? spec_echo(*spec, m.failure.threshold)
                                       : value_with_unit(m.failure.threshold, dim::none)}};
  }
  return j;
}

json surface_echo(const SurfaceSource& s) {
  json j{{"file", s.file},
         {"scale", value_with_unit(s.scale, dim::length)},
         {"element_size", value_with_unit(s.element_size, dim::length)}};
  j["mass"] = s.mass ? value_with_unit(*s.mass, dim::mass) : json("as the file's size gives");
  j["rotate"] = vector_with_unit(s.rotate, dim::angle);
  j["rotate"]["description"] = "about x, then y, then z (world axes) about the centroid";
  j["bottom_center"] =
      s.bottom_center ? vector_with_unit(*s.bottom_center, dim::length) : json("not moved");
  return j;
}

json shape_echo(const ShapeSource& s) {
  json j{{"kind", shape_kind_name(s)}};
  if (const auto* c = std::get_if<CylinderShape>(&s.shape)) {
    j["base_center"] = vector_with_unit(c->base_center, dim::length);
    j["axis"] = vec(c->axis);
    j["radius"] = value_with_unit(c->radius, dim::length);
    j["height"] = value_with_unit(c->height, dim::length);
  } else if (const auto* b = std::get_if<BoxShape>(&s.shape)) {
    j["center"] = vector_with_unit(b->center, dim::length);
    j["size"] = vector_with_unit(b->size, dim::length);
  } else if (const auto* b = std::get_if<SphereShape>(&s.shape)) {
    j["center"] = vector_with_unit(b->center, dim::length);
    j["radius"] = value_with_unit(b->radius, dim::length);
  } else if (const auto* f = std::get_if<FistShape>(&s.shape)) {
    j["center"] = vector_with_unit(f->center, dim::length);
    j["size"] = vector_with_unit(f->size, dim::length);
    j["size"]["description"] = "width across the knuckles, height, depth";
    j["edge_radius"] = value_with_unit(f->edge_radius, dim::length);
    j["facing"] = vec(f->facing);
  }
  j["element_size"] = value_with_unit(s.element_size, dim::length);
  return j;
}

json part_echo(const PartCase& p, bool rigid) {
  json j{{"name", p.name},
         {"material", p.material},
         {"formulation", p.formulation == Formulation::tet4_anp ? "tet4_anp" : "tet4"}};
  if (p.block)
    j["block"] = {{"origin", vector_with_unit(p.block->origin, dim::length)},
                  {"size", vector_with_unit(p.block->size, dim::length)},
                  {"divisions", p.block->divisions}};
  if (p.mesh)
    j["mesh"] = {{"file", p.mesh->file},
                 {"group", p.mesh->group},
                 {"scale", value_with_unit(p.mesh->scale, dim::length)}};
  if (p.surface) j["surface"] = surface_echo(*p.surface);
  if (p.shape) j["shape"] = shape_echo(*p.shape);
  if (rigid) {
    const RigidCase& r = p.rigid;
    json rj{{"velocity", vector_with_unit(r.velocity, dim::velocity)},
            {"angular_velocity", vector_with_unit(r.angular_velocity, dim::angular_velocity)},
            {"free_translation", flags(r.free_translation)},
            {"free_rotation", flags(r.free_rotation)}};
    // Absent values are computed from the mesh: say so rather than echo a number never given.
    rj["mass"] = r.mass ? value_with_unit(*r.mass, dim::mass) : json("from density and volume");
    rj["center"] = r.center ? vector_with_unit(*r.center, dim::length) : json("centre of mass");
    rj["inertia"] = r.inertia ? vector_with_unit(*r.inertia, dim::inertia) : json("from the mesh");
    j["rigid"] = rj;
  }
  return j;
}

json selection_echo(const NodeSelection& s) {
  switch (s.kind) {
  case NodeSelection::Kind::part:
    return {{"part", s.name}};
  case NodeSelection::Kind::node_set:
    return {{"node_set", s.name}};
  case NodeSelection::Kind::box:
    return {{"box",
             {{"min", vector_with_unit(s.box_min, dim::length)},
              {"max", vector_with_unit(s.box_max, dim::length)}}}};
  }
  return {};
}

json velocity_echo(const VelocityCase& v) {
  json j{{"name", v.name},
         {"nodes", selection_echo(v.nodes)},
         {"velocity", vector_with_unit(v.velocity, dim::velocity)},
         {"dofs", flags(v.dofs)}};
  return j;
}

json history_echo(const HistoryCase& h) {
  json j{{"name", h.name}};
  switch (h.kind) {
  case HistoryCase::Kind::node:
    j["node"] = vector_with_unit(h.point, dim::length);
    break;
  case HistoryCase::Kind::part:
    j["part"] = h.target;
    break;
  case HistoryCase::Kind::boundary:
    j["boundary"] = h.target;
    break;
  }
  return j;
}

json run_echo(const RunCase& r) {
  const auto specs = run_param_specs();
  const auto at = [&](std::string_view name, double value) {
    return spec_echo(find_spec(specs, name), value);
  };
  const auto bv = bulk_viscosity_specs();
  return {{"end_time", at("end_time", r.end_time)},
          {"frame_interval", at("frame_interval", r.frame_interval)},
          {"history_interval", at("history_interval", r.history_interval)},
          {"dt_safety", at("dt_safety", r.dt_safety)},
          {"mass_scaling_dt", at("mass_scaling_dt", r.mass_scaling_dt)},
          {"bulk_viscosity",
           {{"quadratic", spec_echo(find_spec(bv, "quadratic"), r.bulk_viscosity_quadratic)},
            {"linear", spec_echo(find_spec(bv, "linear"), r.bulk_viscosity_linear)}}},
          {"threads", r.threads}};
}

} // namespace

json input_echo(const Case& c) {
  json j{{"case_file", c.file}, {"title", c.title}, {"run", run_echo(c.run)}};
  json materials = json::array(), parts = json::array(), fixes = json::array();
  for (const MaterialCase& m : c.materials)
    materials.push_back(material_echo(m));
  for (const PartCase& p : c.parts) {
    const auto m = std::find_if(c.materials.begin(), c.materials.end(),
                                [&](const MaterialCase& x) { return x.name == p.material; });
    parts.push_back(part_echo(p, m != c.materials.end() && m->law == "rigid"));
  }
  for (const FixCase& f : c.fixes)
    fixes.push_back(
        {{"name", f.name}, {"nodes", selection_echo(f.nodes)}, {"dofs", flags(f.dofs)}});
  json initial = json::array(), prescribed = json::array(), histories = json::array();
  for (const VelocityCase& v : c.initial_velocities)
    initial.push_back(velocity_echo(v));
  for (const VelocityCase& v : c.prescribed_velocities)
    prescribed.push_back(velocity_echo(v));
  for (const HistoryCase& h : c.histories)
    histories.push_back(history_echo(h));
  j["materials"] = materials;
  j["parts"] = parts;
  j["fixes"] = fixes;
  j["initial_velocities"] = initial;
  j["prescribed_velocities"] = prescribed;
  j["gravity"] = vector_with_unit(c.gravity, dim::acceleration);
  j["histories"] = histories;
  return j;
}

json model_summary_json(const ModelSummary& s) {
  json parts = json::array();
  const Dimension volume{3, 0, 0};
  for (const PartSummary& p : s.parts) {
    json j{
        {"name", p.name},
        {"law", p.law},
        {"formulation", p.formulation},
        {"geometry", p.geometry},
        {"elements", p.elements},
        {"volume", value_with_unit(p.volume, volume)},
        {"mass", value_with_unit(p.mass, dim::mass)},
        {"added_mass", value_with_unit(p.added_mass, dim::mass)},
        {"bounding_box",
         {{"min", vec(p.box_min)}, {"max", vec(p.box_max)}, {"unit", si_unit_name(dim::length)}}}};
    if (p.geometry == "surface") {
      j["surface_volume"] = value_with_unit(p.surface_volume, volume);
      j["surface_volume"]["description"] = "enclosed by the surface after scaling and rotation";
      j["meshed_volume"] = value_with_unit(p.meshed_volume, volume);
      j["meshed_volume"]["description"] =
          "of the tetrahedra as meshed, before the scaling to the exact mass (with mass)";
    }
    parts.push_back(j);
  }
  return {{"nodes", s.nodes},
          {"elements", s.elements},
          {"initial_dt", value_with_unit(s.initial_dt, dim::time)},
          {"parts", parts}};
}

nlohmann::ordered_json settle_report(const SettledGeometry& g) {
  return {{"histories", "settle/histories.csv"},
          {"end_time", value_with_unit(g.stats.end_time, dim::time)},
          {"steps", g.stats.steps},
          {"wall_seconds", g.stats.wall_seconds},
          {"final_kinetic_energy", value_with_unit(g.final_kinetic_energy, dim::energy)},
          {"peak_kinetic_energy", value_with_unit(g.peak_kinetic_energy, dim::energy)},
          {"gravity_work", value_with_unit(g.gravity_work, dim::energy)},
          {"description", "the settled shape is the stress-free reference of the run"}};
}

json run_statistics_json(const RunStatistics& s) {
  return {{"completed", s.completed},
          {"stop_reason", s.stop_reason},
          {"steps", s.steps},
          {"end_time", value_with_unit(s.end_time, dim::time)},
          {"min_dt", value_with_unit(s.min_dt, dim::time)},
          {"max_dt", value_with_unit(s.max_dt, dim::time)},
          {"wall_seconds", s.wall_seconds},
          {"output_seconds", s.output_seconds},
          {"ns_per_element_step", s.ns_per_element_step},
          {"energy_error", s.energy_error},
          {"threads", s.threads},
          {"wait_policy", s.wait_policy},
          {"phase_seconds",
           {{"elements", s.phases.elements},
            {"contact_search", s.phases.contact_search},
            {"contact_forces", s.phases.contact_forces},
            {"gather_update", s.phases.gather_update},
            {"outputs", s.phases.outputs}}}};
}

json provenance_json(const Case& c) {
  return {{"program", "blunt"},
          {"version", version_string},
          {"git_hash", git_hash},
          {"case_file", c.file},
          {"case_sha256", sha256_hex(c.text)}};
}

json make_report(const Case& c, const ModelSummary& model, const RunStatistics& run,
                 const OutputFiles& files) {
  return {{"provenance", provenance_json(c)},
          {"input", input_echo(c)},
          {"model", model_summary_json(model)},
          {"run", run_statistics_json(run)},
          {"outputs",
           {{"histories", files.histories},
            {"history_rows", files.history_rows},
            {"frames", files.frames_pvd},
            {"frame_count", files.frame_count}}}};
}

void write_json_file(const std::string& path, const json& report) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot open '" + tmp + "' for writing");
    // Replace, not throw on, invalid UTF-8 (a title typed in Latin-1): the report must be written.
    out << report.dump(2, ' ', false, json::error_handler_t::replace) << '\n';
    out.flush();
    if (!out) throw std::runtime_error("error while writing '" + tmp + "' (disk full?)");
  }
  std::filesystem::rename(tmp, path);
}

} // namespace blunt
