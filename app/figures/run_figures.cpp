#include "app/figures/run_figures.hpp"

#include "app/figures/figure_files.hpp"
#include "app/figures/render_command.hpp"
#include "app/figures/report_html.hpp"
#include "app/output/report.hpp"
#include "model/core/number_text.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <optional>

namespace blunt {
namespace {

bool has_part_like(const ResultDir& r, const std::string& prefix) {
  return std::any_of(r.part_names.begin(), r.part_names.end(),
                     [&](const std::string& n) { return n.rfind(prefix, 0) == 0; });
}

// The striker's peak contact force (filtered as the injury outcome filters it) and its time:
// the contact pair named after the punch's part, from report.json.
struct StrikerPeak {
  double force = 0, time = 0;
  std::string filter;
};
std::optional<StrikerPeak> striker_peak(const ResultDir& r) {
  if (!r.report.contains("punch") || !r.report.contains("injury")) return std::nullopt;
  const auto& punch = r.report["punch"];
  const auto& peaks = r.report["injury"].value("contact_peaks", nlohmann::ordered_json());
  if (!punch.is_object() || !punch.contains("part") || !punch["part"].is_string() ||
      !peaks.is_object())
    return std::nullopt;
  const std::string prefix = punch["part"].get<std::string>() + "_";
  for (const auto& [pair, peak] : peaks.items())
    if (pair.rfind(prefix, 0) == 0 && peak.is_object() && peak.contains("time_s") &&
        peak["time_s"].is_number() && peak.contains("peak_force_n"))
      return StrikerPeak{peak["peak_force_n"].get<double>(), peak["time_s"].get<double>(),
                         peak.value("filter", std::string("unfiltered"))};
  return std::nullopt;
}

// The top of the organ figures' colour scale: the organ's element peak strain, or 1.25 times
// its threshold when that is higher (render/strain_map.cpp, default_scale).
std::optional<double> organ_scale_top(const ResultDir& r) {
  if (!r.report.contains("injury")) return std::nullopt;
  const auto& organ = r.report["injury"].value("organ", nlohmann::ordered_json());
  if (!organ.is_object() || !organ.contains("element_wise")) return std::nullopt;
  const auto& e = organ["element_wise"];
  const double threshold = e.value("strain_threshold", 0.0), peak = e.value("peak_strain", 0.0);
  const double top = std::max(peak, 1.25 * threshold);
  if (!(top > 0) || !std::isfinite(top)) return std::nullopt;
  return top;
}

void add_map(const ResultDir& r, RenderOptions o, const std::string& stem,
             const std::string& caption, RunFigures& out) {
  o.output = (r.dir / "figures" / (stem + ".png")).string();
  try {
    render_to_file(r, o);
    out.figures.push_back({"figures/" + stem + ".png", caption, "map"});
  } catch (const std::exception& e) {
    out.notes.push_back(stem + " left out: " + e.what());
  }
}

// report.json was written before the figures: what they could not draw joins its run.warnings,
// so that the folder says it, not only the terminal.
void add_run_warnings(const std::filesystem::path& dir, const std::vector<std::string>& warnings) {
  if (warnings.empty()) return;
  const std::filesystem::path path = dir / "report.json";
  std::ifstream in(path);
  nlohmann::ordered_json report = nlohmann::ordered_json::parse(in, nullptr, false);
  in.close();
  if (report.is_discarded() || !report.contains("run")) return;
  for (const std::string& w : warnings)
    report["run"]["warnings"].push_back(w);
  write_json_file(path.string(), report);
}

} // namespace

RunFigures write_run_figures(const ResultDir& r, const FigureSettings& s) {
  RunFigures out;
  RenderOptions base;
  base.result_dir = r.dir.string();
  base.size = std::to_string(s.width) + "x" + std::to_string(s.height);
  base.camera = r.punch_direction ? "along_punch" : "anterior";
  const std::string view = r.punch_direction ? "seen along the punch" : "seen from in front";
  const std::string organ = r.organ;
  if (!organ.empty()) {
    RenderOptions o = base;
    o.parts = {organ};
    add_map(r, o, "organ_strain",
            "Maximum principal strain of the " + organ + " at its peak-strain frame, " + view +
                "; the colour bar marks the threshold of element strain (the map shows each "
                "element's own strain, not the average the injury criteria compare).",
            out);
    // The organ at the striker's peak force too: in a pendulum blow its own peak strain can come
    // while the load falls.
    if (const std::optional<StrikerPeak> load = striker_peak(r)) {
      RenderOptions at_load = o;
      at_load.time = std::to_string(load->time);
      const std::optional<double> top = organ_scale_top(r);
      if (top) at_load.range = "0," + std::to_string(*top); // the run's peak stays on the bar
      add_map(r, at_load, "organ_at_peak_force",
              "The " + organ + " at the striker's peak force (" +
                  number_text("%.2f", load->force * 1e-3) + " kN, " + load->filter + ", at " +
                  number_text("%.1f", load->time * 1e3) + " ms), " + view +
                  (top ? ", on a scale up to the run's element peak strain (" +
                             number_text("%.2g", *top) + ")"
                       : std::string()) +
                  ".",
              out);
    }
    if (has_part_like(r, "rib")) {
      o.translucent = {"rib*"};
      add_map(r, o, "organ_in_ribs",
              "The " + organ + " inside the translucent ribs at the same frame.", out);
      o.translucent.clear();
    }
    o.section = true;
    add_map(r, o, "organ_section",
            "Section of the " + organ +
                " through its peak-strain element, normal to the impact direction.",
            out);
    o.section = false;
    o.montage = 6;
    add_map(r, o, "organ_montage",
            "The " + organ + " at six times on one colour scale (time course).", out);
  }
  // Where the load went in a torso: the ribs' plastic strain, with the striker (the figure
  // `blunt render --field plastic_strain --parts 'rib_*' <striker>` draws).
  if (has_part_like(r, "rib_")) {
    RenderOptions ribs = base;
    ribs.field = "plastic_strain";
    ribs.parts = {"rib_*"};
    ribs.range = "0,0.02"; // up to the failure strain
    // Which rib is which, and a ring where one broke (first eroded), with its time.
    if (std::any_of(r.part_names.begin(), r.part_names.end(), [](const std::string& n) {
          return n.starts_with("rib_") && n.ends_with("_cortical");
        }))
      ribs.labels = {"rib_*_cortical"};
    // At the organ's peak-strain frame (the organ figures' moment), else the ribs' own peak.
    const auto& injury = r.report.contains("injury") ? r.report["injury"] : nullptr;
    const bool at_organ_peak = injury.is_object() && injury.contains("organ") &&
                               injury["organ"].contains("peak_strain_time_s") &&
                               injury["organ"]["peak_strain_time_s"].is_number();
    if (at_organ_peak)
      ribs.time = std::to_string(injury["organ"]["peak_strain_time_s"].get<double>());
    const nlohmann::ordered_json& punch = r.report.contains("punch") ? r.report["punch"] : nullptr;
    if (punch.is_object() && punch.contains("part") && punch["part"].is_string())
      ribs.parts.push_back(punch["part"].get<std::string>());
    add_map(r, ribs, "ribs_plastic_strain",
            "Plastic strain of the ribs" +
                std::string(ribs.parts.size() > 1 ? " with the striker" : "") +
                (at_organ_peak ? " at the " + organ + "'s peak-strain frame, "
                               : std::string(" at their peak frame, ")) +
                view +
                "; the scale ends at 0.02, where seed 001's cortex fails; the ribs are "
                "named and a ring marks where one broke.",
            out);
  }
  RenderOptions whole = base;
  // On the organ's scale, where there is one: with its own, the most strained part (a crushed
  // lump at 1.9) leaves skin and organ one dark colour. Parts strained beyond it saturate.
  std::string scale_note;
  if (const std::optional<double> top = organ_scale_top(r)) {
    whole.range = "0," + std::to_string(*top);
    scale_note = "; on the " + organ + "'s scale (0 to " + number_text("%.2g", *top) +
                 "), parts strained beyond it at the top colour";
  }
  add_map(r, whole, "model_strain",
          "The whole model" + std::string(r.punch_direction ? " with the fist" : "") +
              " at the frame of the largest strain, " + view + scale_note + ".",
          out);
  whole.range.clear();
  if (organ.empty()) {
    whole.section = true;
    add_map(r, whole, "model_section",
            "Section through the peak-strain element, normal to the view.", out);
    whole.section = false;
    whole.montage = 6;
    add_map(r, whole, "model_montage", "Six times on one colour scale (time course).", out);
  }
  try {
    write_run_plots(r, s, out);
  } catch (const std::exception& e) {
    out.notes.push_back(std::string("plots left out: ") + e.what());
  }
  return out;
}

std::vector<std::string> write_figures_and_report(const std::filesystem::path& dir,
                                                  const FigureSettings& settings) {
  std::vector<std::string> warnings;
  try {
    ResultDir result = open_result_dir(dir);
    const RunFigures figures = write_run_figures(result, settings);
    for (const std::string& n : figures.notes)
      if (n.find("left out") != std::string::npos) warnings.push_back("figures: " + n);
    for (const std::string& w : remove_incomplete_figures(dir))
      warnings.push_back(w);
    if (result.report.contains("run"))
      for (const std::string& w : warnings)
        result.report["run"]["warnings"].push_back(w);
    write_report_html(result, figures);
  } catch (const std::exception& e) {
    warnings.push_back(std::string("figures and report.html not written: ") + e.what());
  }
  // Whatever failed above, nothing truncated stays (a failed page write is caught here), and
  // every warning is in report.json. That last write must succeed: it throws, and the run says
  // its results could not be written.
  for (const std::string& w : remove_incomplete_figures(dir))
    if (std::find(warnings.begin(), warnings.end(), w) == warnings.end()) warnings.push_back(w);
  add_run_warnings(dir, warnings);
  return warnings;
}

} // namespace blunt
