#include "app/output/report.hpp"

#include "app/case/case_content_key.hpp"
#include "app/output/input_echo.hpp"
#include "blunt_version.hpp"
#include "model/core/sha256.hpp"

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

json value_with_unit(double value, Dimension d) {
  return {{"value", value}, {"unit", si_unit_name(d)}};
}

} // namespace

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
        {"nodes", p.nodes},
        {"volume", value_with_unit(p.volume, volume)},
        {"mass", value_with_unit(p.mass, dim::mass)},
        {"added_mass", value_with_unit(p.added_mass, dim::mass)},
        {"bounding_box",
         {{"min", vec(p.box_min)}, {"max", vec(p.box_max)}, {"unit", si_unit_name(dim::length)}}},
        {"quality",
         {{"min", p.quality_min},
          {"mean", p.quality_mean},
          {"measure", "normalised radius ratio 3 r_in / R_circ (1: regular tetrahedron)"}}},
        {"min_length", value_with_unit(p.min_length, dim::length)},
        {"stable_dt", value_with_unit(p.stable_dt, dim::time)}};
    if (p.geometry == "surface") {
      j["surface_volume"] = value_with_unit(p.surface_volume, volume);
      j["surface_volume"]["description"] = "enclosed by the surface after scaling and rotation";
      j["meshed_volume"] = value_with_unit(p.meshed_volume, volume);
      j["meshed_volume"]["description"] =
          "of the tetrahedra as meshed, before the scaling to the exact mass (with mass)";
    }
    parts.push_back(j);
  }
  json added = json::array();
  for (const ModelSummary::AddedMass& a : s.added_masses)
    added.push_back(
        {{"name", a.name}, {"nodes", a.nodes}, {"mass", value_with_unit(a.mass, dim::mass)}});
  return {{"nodes", s.nodes},
          {"elements", s.elements},
          {"initial_dt", value_with_unit(s.initial_dt, dim::time)},
          {"mass", value_with_unit(s.mass, dim::mass)},
          {"bounding_box",
           {{"min", vec(s.box_min)}, {"max", vec(s.box_max)}, {"unit", si_unit_name(dim::length)}}},
          {"parts", parts},
          {"added_masses", added}};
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

json contacts_json(const RunStatistics& s) {
  json pairs = json::array();
  for (const ContactPairSummary& c : s.contacts) {
    json first_release = nullptr; // where the parts first went through
    if (c.released_nodes > 0)
      first_release = {{"node", c.first_release_node},
                       {"part", c.first_release_part},
                       {"position_m", vec(c.first_release_position)}};
    pairs.push_back({{"name", c.name},
                     {"method", c.method},
                     {"peak_force", value_with_unit(c.peak_force, dim::force)},
                     {"max_penetration", value_with_unit(c.max_penetration, dim::length)},
                     {"released_nodes", c.released_nodes},
                     {"released_peak", c.released_peak},
                     {"first_release_time", c.first_release_time < 0
                                                ? json(nullptr)
                                                : value_with_unit(c.first_release_time, dim::time)},
                     {"first_release", first_release},
                     {"description", "released_nodes: distinct nodes that went deeper than a "
                                     "face's depth limit and passed through (0 for a result)"}});
  }
  return pairs;
}

json assembled_step_json(const RunStatistics& s) {
  if (!s.assembled_step) return nullptr;
  const AssembledStep& a = *s.assembled_step;
  json parts = json::array();
  for (const auto& p : a.parts)
    parts.push_back({{"part", p.part}, {"kinetic", p.share}, {"strain", p.strain_share}});
  return {{"critical_dt", value_with_unit(a.critical_dt, dim::time)},
          {"step_factor", s.step_factor},
          {"lanczos_steps", a.iterations},
          {"ritz_residual", a.ritz_residual},
          {"seconds", s.assembled_step_seconds},
          {"mode_parts", parts},
          {"mode_peak_m", {a.peak_position.x(), a.peak_position.y(), a.peak_position.z()}},
          {"mode_peak_element", a.peak_element},
          {"mode_peak_element_quality", a.peak_element_quality},
          {"description", "critical step 2/omega_max of the assembled model at t = 0 (Lanczos on "
                          "the element pass; contacts not counted); every step is the element "
                          "estimate times step_factor, so that the first is at most dt_safety "
                          "times critical_dt; mode_parts: the shares of the fastest mode's kinetic "
                          "(by node) and strain energy (by element) per part"}};
}

json subcycling_json(const SubcyclingSummary& s) {
  if (!s.on) return nullptr;
  json bins = json::array();
  long long updates = 0;
  for (size_t level = 0; level < s.elements.size(); ++level) {
    const long long done = level < s.element_updates.size() ? s.element_updates[level] : 0;
    updates += done;
    bins.push_back({{"bin", level},
                    {"step_ratio", 1L << level},
                    {"elements", s.elements[level]},
                    {"nodes", s.nodes[level]},
                    {"element_updates", done}});
  }
  json parts = json::array();
  for (const auto& [name, counts] : s.part_elements)
    parts.push_back({{"part", name}, {"elements_per_bin", counts}});
  return {{"bins", bins},
          {"parts", parts},
          {"elements_at_start", s.elements_at_start},
          {"own_bins_at_start", s.own_bins_at_start},
          {"fine_nodes_at_start", s.fine_nodes_at_start},
          {"element_updates", updates},
          {"single_rate_updates", s.single_rate_updates},
          {"update_ratio", updates > 0 ? double(s.single_rate_updates) / double(updates) : 0.0},
          {"rebins", s.rebins},
          {"late_elements", s.late_elements},
          {"description", "multi-rate stepping ([run] subcycling): bin L steps 2^L fine steps; "
                          "elements and nodes per bin at the last binning (parts: per part; "
                          "elements_at_start: at the first; own_bins_at_start: by their own "
                          "stable step alone; fine_nodes_at_start: nodes that contact, rigid "
                          "bodies and surface effects put in bin 0), element updates per bin "
                          "over the run; single_rate_updates: elements x fine steps; "
                          "late_elements: found at a cycle's end with a stable step below the "
                          "step their bin took (docs/time_loop.md)"}};
}

json most_crushed_json(const CrushedElement& c) {
  if (c.element < 0) return nullptr;
  return {{"element", c.element},
          {"part", c.part},
          {"position_m", {c.position.x(), c.position.y(), c.position.z()}},
          {"altitude", value_with_unit(c.altitude, dim::length)},
          {"initial_altitude", value_with_unit(c.initial_altitude, dim::length)},
          {"description", "at the end of the run, the alive element whose smallest altitude fell "
                          "most against its initial one: where a falling step comes from (the "
                          "stable step of a tetrahedron scales with its altitude)"}};
}

json kinematic_solves_json(const RunStatistics& s) {
  const KinematicSolveStats& k = s.kinematic_solves;
  if (k.solves == 0) return nullptr;
  return {{"solves", k.solves},
          {"mean_sweeps", double(k.sweeps) / double(k.solves)},
          {"most_sweeps", k.most_sweeps},
          {"sweep_cap", s.kinematic_sweep_cap},
          {"at_cap", k.at_cap},
          {"first_at_cap_time", k.first_cap_time < 0 ? json(nullptr) : json(k.first_cap_time)},
          {"mean_constraints", double(k.constraints) / double(k.solves)},
          {"description", "projected Gauss-Seidel solves of the kinematic pairs between deformable "
                          "parts, one per step with a constraint: sweeps to the tolerance, and "
                          "the solves that stopped unconverged at the cap (docs/contact.md)"}};
}

json run_statistics_json(const RunStatistics& s) {
  return {{"completed", s.completed},
          {"stop_reason", s.stop_reason},
          {"steps", s.steps},
          {"end_time", value_with_unit(s.end_time, dim::time)},
          {"min_dt", value_with_unit(s.min_dt, dim::time)},
          {"min_stable_dt", value_with_unit(s.min_stable_dt, dim::time)},
          {"min_stable_dt_time", value_with_unit(s.min_stable_dt_time, dim::time)},
          {"most_crushed_element", most_crushed_json(s.most_crushed)},
          {"max_dt", value_with_unit(s.max_dt, dim::time)},
          {"wall_seconds", s.wall_seconds},
          {"output_seconds", s.output_seconds},
          {"ns_per_element_step", s.ns_per_element_step},
          {"energy_error", s.energy_error},
          {"threads", s.threads},
          {"wait_policy", s.wait_policy},
          {"assembled_step", assembled_step_json(s)},
          {"phase_seconds",
           {{"elements", s.phases.elements},
            {"contact_search", s.phases.contact_search},
            {"contact_forces", s.phases.contact_forces},
            {"gather_update", s.phases.gather_update},
            {"outputs", s.phases.outputs}}},
          {"contacts", contacts_json(s)},
          {"kinematic_contact_solves", kinematic_solves_json(s)},
          {"subcycling", subcycling_json(s.subcycling)},
          {"warnings", s.warnings}};
}

json provenance_json(const Case& c) {
  FileHashes files;
  return {{"program", "blunt"},
          {"version", version_string},
          {"git_hash", git_hash},
          {"case_file", c.file},
          {"case_sha256", sha256_hex(c.text)},
          {"overrides", c.overrides},
          {"content_sha256", case_content_key(c, files)}};
}

// The blow as struck: the impactor's momentum and where it met the skin.
json punch_json(const Case& c, const ModelSummary& model) {
  if (!c.punch) return nullptr;
  const PunchCase& p = *c.punch;
  json j{{"direction", p.direction_name},
         {"direction_vector", {p.direction.x(), p.direction.y(), p.direction.z()}},
         {"speed_m_s", p.speed},
         {"impactor", impactor_name(p.impactor)},
         {"fist", p.impactor != Impactor::fist ? json(nullptr)
                  : p.mass_given               ? json("fist_mass")
                                               : json(p.fist_preset)},
         {"mass_kg", p.mass},
         {"momentum_kg_m_s", p.momentum()},
         {"kinetic_energy_j", 0.5 * p.mass * p.speed * p.speed},
         {"aim_m", {p.aim.x(), p.aim.y(), p.aim.z()}},
         {"part", p.fist_part}};
  if (model.strike) {
    const Vec3& s = model.strike->skin_point;
    j["skin_point_m"] = {s.x(), s.y(), s.z()};
    j["aim_depth_m"] = model.strike->depth_of_aim;
  }
  return j;
}

json make_report(const Case& c, const ModelSummary& model, const RunStatistics& run,
                 const OutputFiles& files) {
  return {{"provenance", provenance_json(c)},
          {"punch", punch_json(c, model)},
          {"input", input_echo(c)},
          {"model", model_summary_json(model)},
          {"run", run_statistics_json(run)},
          {"outputs",
           {{"histories", files.histories},
            {"history_rows", files.history_rows},
            {"frames", files.frames_pvd},
            {"frame_count", files.frame_count},
            {"sha256", files.sha256}}}};
}

void write_json_file(const std::string& path, const json& report) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot open '" + tmp + "' for writing");
    // Replace, not throw on, invalid UTF-8 (a title typed in Latin-1): the report must be written.
    out << report.dump(2, ' ', false, json::error_handler_t::replace) << '\n';
    out.flush();
    if (!out) {
      out.close();
      std::error_code ignored;
      std::filesystem::remove(tmp, ignored); // a failed write leaves nothing behind
      throw std::runtime_error("error while writing '" + tmp + "' (disk full?)");
    }
  }
  std::filesystem::rename(tmp, path);
}

} // namespace blunt
