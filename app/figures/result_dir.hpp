// A finished run's folder as the renderer sees it: report.json (case, part names, injury
// threshold, punch direction; optional) and frames/frames.pvd with its .vtu frames (required).
#pragma once

#include "model/data/injury_case.hpp"
#include "model/io/vtu_reader.hpp"

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace blunt {

// Bad input to `blunt render` (exit 2): the message names the folder or option and the fix.
class RenderInputError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

struct ResultDir {
  std::filesystem::path dir;
  nlohmann::ordered_json report = nlohmann::ordered_json::object(); // {} without report.json
  std::vector<PvdEntry> frames;
  std::vector<std::string> part_names;    // from report.json's model summary; may be empty
  std::string case_name;                  // the case file's stem, else the folder's name
  std::optional<double> strain_threshold; // [injury] organ threshold (of the averaged strain)
  // The element strain's threshold (injury.organ.element_wise; older reports: strain_threshold),
  // which the strain maps mark, since they show each element's own strain.
  std::optional<double> element_strain_threshold;
  std::string organ;                                 // [injury] organ part, "" without
  StrainMeasure strain_measure = StrainMeasure::log; // [injury] strain_measure
  std::optional<Vec3> punch_direction;               // [punch] unit direction

  // Frame i with the part names filled in ("part <i>" where report.json has none) and
  // max_principal_strain computed in the run's strain measure (frames store positions only).
  VtuFrame read_frame(std::size_t i) const;
  // The index of the frame nearest time t; throws RenderInputError when t lies outside the
  // run by more than half a frame interval.
  std::size_t frame_at(double t) const;
};

// Throws RenderInputError when the folder or its frames are missing or unreadable.
ResultDir open_result_dir(const std::filesystem::path& dir);

} // namespace blunt
