#include "app/figures/result_dir.hpp"

#include "model/core/number_text.hpp"
#include "render/fields.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>

namespace blunt {

namespace fs = std::filesystem;

namespace {

// Whether a frame file ends as a VTK XML file does ("</VTKFile>" in its last bytes): a frame cut
// short by a full disk or a kill does not.
bool ends_complete(const fs::path& file) {
  std::ifstream in(file, std::ios::binary | std::ios::ate);
  if (!in) return false;
  const std::streamoff size = in.tellg();
  const std::streamoff tail = std::min<std::streamoff>(size, 64);
  std::string last(static_cast<std::size_t>(tail), '\0');
  in.seekg(size - tail);
  in.read(last.data(), tail);
  return last.find("</VTKFile>") != std::string::npos;
}

// Every frame frames.pvd lists is there and complete, so no figure is drawn from a result with a
// hole in it; the message names the first missing or truncated frame.
void check_frames(const fs::path& frames_dir, const std::vector<PvdEntry>& frames) {
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const fs::path file = frames_dir / frames[i].file;
    const std::string which = "frame " + std::to_string(i) +
                              " (t = " + number_text("%.4g", frames[i].time * 1e3) + " ms, " +
                              file.string() + ")";
    if (!fs::is_regular_file(file))
      throw RenderInputError(which + ", listed in frames.pvd, is missing: the result folder is "
                                     "damaged; run the case again");
    if (!ends_complete(file))
      throw RenderInputError(which + " is truncated (it does not end with </VTKFile>): the "
                                     "result folder is damaged; run the case again");
  }
}

} // namespace

ResultDir open_result_dir(const fs::path& dir) {
  ResultDir r;
  r.dir = dir;
  if (fs::is_regular_file(dir))
    throw RenderInputError("'" + dir.string() +
                           "' is a file, not a result folder: give the folder `blunt run` wrote "
                           "(-o DIR)");
  if (!fs::is_directory(dir))
    throw RenderInputError("result folder '" + dir.string() +
                           "' does not exist: give the folder `blunt run` wrote (-o DIR)");
  const fs::path pvd = dir / "frames" / "frames.pvd";
  if (!fs::is_regular_file(pvd))
    throw RenderInputError("'" + dir.string() + "' has no frames (" + pvd.string() +
                           " is missing): render a folder written by `blunt run`");
  try {
    r.frames = read_pvd(pvd.string());
  } catch (const VtuReadError& e) {
    throw RenderInputError(e.what());
  }
  if (r.frames.empty())
    throw RenderInputError("'" + pvd.string() + "' lists no frames: the run wrote none");
  check_frames(dir / "frames", r.frames);
  const fs::path report = dir / "report.json";
  if (fs::is_regular_file(report)) {
    std::ifstream in(report);
    r.report = nlohmann::ordered_json::parse(in, nullptr, false);
    if (r.report.is_discarded())
      throw RenderInputError("'" + report.string() + "' is not valid JSON");
  }
  r.case_name = dir.filename().string();
  const auto& j = r.report;
  if (j.contains("provenance") && j["provenance"].contains("case_file") &&
      j["provenance"]["case_file"].is_string())
    r.case_name = fs::path(j["provenance"]["case_file"].get<std::string>()).stem().string();
  if (j.contains("model") && j["model"].contains("parts"))
    for (const auto& p : j["model"]["parts"])
      r.part_names.push_back(p.value("name", ""));
  if (j.contains("injury") && j["injury"].is_object() && j["injury"].contains("organ") &&
      j["injury"]["organ"].is_object()) {
    const auto& organ = j["injury"]["organ"];
    if (organ.contains("strain_threshold") && organ["strain_threshold"].is_number())
      r.strain_threshold = organ["strain_threshold"].get<double>();
    r.element_strain_threshold = r.strain_threshold;
    if (organ.contains("element_wise") && organ["element_wise"].is_object() &&
        organ["element_wise"].contains("strain_threshold") &&
        organ["element_wise"]["strain_threshold"].is_number())
      r.element_strain_threshold = organ["element_wise"]["strain_threshold"].get<double>();
    r.organ = organ.value("part", "");
    const std::string measure = organ.value("strain_measure", "log");
    r.strain_measure = measure == "green"         ? StrainMeasure::green
                       : measure == "engineering" ? StrainMeasure::engineering
                                                  : StrainMeasure::log;
  }
  if (j.contains("punch") && j["punch"].is_object() && j["punch"].contains("direction_vector")) {
    const auto& d = j["punch"]["direction_vector"];
    r.punch_direction =
        Vec3(d[0].get<double>(), d[1].get<double>(), d[2].get<double>()).normalized();
  }
  return r;
}

VtuFrame ResultDir::read_frame(std::size_t i) const {
  const fs::path file = dir / "frames" / frames.at(i).file;
  VtuFrame f;
  try {
    f = read_vtu(file.string());
  } catch (const VtuReadError& e) {
    throw RenderInputError(e.what());
  }
  int parts = 0;
  for (int p : f.topology.tet_part)
    parts = std::max(parts, p + 1);
  f.topology.part_names = part_names;
  for (int p = int(f.topology.part_names.size()); p < parts; ++p)
    f.topology.part_names.push_back("part " + std::to_string(p));
  if (!f.frame.element_fields.count("max_principal_strain"))
    add_max_principal_strain(f.topology, f.frame, strain_measure);
  return f;
}

std::size_t ResultDir::frame_at(double t) const {
  const double first = frames.front().time, last = frames.back().time;
  const double slack = frames.size() > 1 ? 0.5 * (last - first) / double(frames.size() - 1) : 0.0;
  if (!std::isfinite(t) || t < first - slack - 1e-15 || t > last + slack + 1e-15)
    throw RenderInputError("time " + std::to_string(t * 1e3) + " ms lies outside the run (" +
                           std::to_string(first * 1e3) + " to " + std::to_string(last * 1e3) +
                           " ms): choose --time within it");
  std::size_t best = 0;
  for (std::size_t i = 1; i < frames.size(); ++i)
    if (std::abs(frames[i].time - t) < std::abs(frames[best].time - t)) best = i;
  return best;
}

} // namespace blunt
