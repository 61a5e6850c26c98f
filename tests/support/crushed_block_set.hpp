// A calibration set small enough for CI: a 20 x 20 x 10 mm block of soft hyper-viscoelastic
// tissue (192 tetrahedra) on a fixed base, struck by a 50 g rigid plate at 0.4-1.5 m/s, each run
// a few hundred steps. Measured per case: the plate's peak force and the block's peak
// compression. The set's candidate effects are a fast Prony term (1 ms) and the matrix's C10.
// `write_crushed_block_set` writes the template, the validation set and the calibration set
// into a folder; the data table is the caller's.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

namespace blunt::testing {

inline const char* crushed_block_template = R"(title = "crushed block {{id}}"
[run]
end_time = "40 ms"
history_interval = "0.05 ms"
end_on_rebound = "plate"

[[material]]
name = "tissue"
law = "mooney_rivlin"
density = "1000 kg/m^3"
nu = 0.49
C10 = "20 kPa"
C01 = "5 kPa"
viscoelastic = { G1 = "1 kPa", beta1 = "10 1/s" }

[[material]]
name = "steel"
law = "rigid"
density = "7850 kg/m^3"

[[part]]
name = "block"
material = "tissue"
formulation = "tet4_anp"
block = { origin = [0, 0, 0], size = ["20 mm", "20 mm", "10 mm"], divisions = [4, 4, 2] }

[[part]]
name = "plate"
material = "steel"
shape = { kind = "plate", center = ["10 mm", "10 mm", 0], size = ["40 mm", "40 mm", "4 mm"], element_size = "20 mm" }
rigid = { mass = "50 g", velocity = [0, 0, {{velocity}}], free_translation = [false, false, true], free_rotation = [false, false, false] }
place = { above = "block", gap = "0.2 mm" }

[[fix]]
name = "base"
box = { min = ["-1 mm", "-1 mm", "-1 mm"], max = ["21 mm", "21 mm", "0.1 mm"] }
dofs = ["z"]

[[fix]]
name = "corner"
box = { min = ["-1 mm", "-1 mm", "-1 mm"], max = ["0.1 mm", "0.1 mm", "0.1 mm"] }

[[contact]]
name = "plate_block"
parts = ["plate", "block"]

[[history]]
name = "plate"
part = "plate"

[[history]]
name = "plate_node"
node = ["30 mm", "30 mm", "14.2 mm"]
)";

inline const char* crushed_block_validation = R"(title = "crushed block"
data = "data.csv"
template = "block.case.toml"
id = "id"
[parameters]
velocity = { column = "velocity_m_s", unit = "m/s", scale = -1 }
[[compare]]
name = "peak_force"
kind = "peak"
measured = "peak_force_N"
value = "plate_block.fz"
[[compare]]
name = "peak_strain"
kind = "peak_strain"
measured = "peak_strain_pct"
measured_scale = 0.01
value = "plate_block.fz"
travel = "plate_node.uz"
height_part = "block"
)";

// `baseline`: the [baseline] table (e.g. a hidden effect switched on for the "measurements").
inline std::string crushed_block_calibration(const std::string& baseline, bool with_effects) {
  std::string s = R"(title = "crushed block calibration"
validation = "block.toml"
[covariates]
impactor_mass = "50 g"
speed = { column = "velocity_m_s", unit = "m/s" }
peak_force = { column = "peak_force_N", unit = "N" }
peak_strain = { column = "peak_strain_pct", scale = 0.01 }
height_part = "block"
)" + baseline;
  if (with_effects)
    s += R"(
[[effect]]
name = "fast_viscoelasticity"
summary = "a short-time Prony term (beta = 1000 1/s): rate stiffening"
signature = "the model too soft: force too low, compression too large"
set = { "material[tissue].viscoelastic.G2" = "{{G_fast}}", "material[tissue].viscoelastic.beta2" = "1000 1/s" }
[[effect.parameter]]
name = "G_fast"
unit = "kPa"
bounds = [2, 60]
start = 5
neutral = 0
scale = "log"

[[effect]]
name = "matrix_stiffness"
summary = "another C10 of the Mooney-Rivlin matrix"
signature = "force and compression off in opposite senses at every rate"
set = { "material[tissue].C10" = "{{C10}}" }
[[effect.parameter]]
name = "C10"
unit = "kPa"
bounds = [10, 40]
start = 20
neutral = 20
)";
  return s;
}

// A set-up candidate to append to the calibration set: the plate stopped once the block is
// compressed by `arrest` of its height (rigid = { stop = ... }), bounded where every speed of
// the set reaches the stop (the slowest compresses the free block by 11 %).
inline const char* crushed_block_arrest_effect = R"(
[[effect]]
name = "impactor_arrest"
summary = "the plate stopped once the block is compressed by a fraction of its height"
signature = "compression capped at one value at every speed, force lowered most at high speed"
set = { "part[plate].rigid.stop.compression" = "{{arrest}}", "part[plate].rigid.stop.of" = '"block"' }
[[effect.parameter]]
name = "arrest"
bounds = [0.05, 0.11]
start = 0.1
neutral = 1
)";

// A rate candidate that fits its time constant: a Prony term with both its modulus and its decay
// constant free (log scales), as the shipped sets' `rate_stiffening`; 3 x 3 designed runs.
inline const char* crushed_block_rate_effect = R"(
[[effect]]
name = "rate_stiffening"
summary = "a Prony term G3 with its decay constant beta3 fitted: rate stiffening of any time constant"
signature = "force and compression off by amounts that change with the strain rate"
set = { "material[tissue].viscoelastic.G3" = "{{G_rate}}", "material[tissue].viscoelastic.beta3" = "{{beta_rate}}" }
[[effect.parameter]]
name = "G_rate"
unit = "kPa"
bounds = [10, 100]
start = 20
neutral = 0
scale = "log"
[[effect.parameter]]
name = "beta_rate"
unit = "1/s"
bounds = [100, 2000]
start = 1000
neutral = 1000
scale = "log"
)";

inline void write_crushed_block_set(const std::filesystem::path& dir) {
  std::ofstream(dir / "block.case.toml") << crushed_block_template;
  std::ofstream(dir / "block.toml") << crushed_block_validation;
}

// The block's force curve as a calibration target (`[[compare]] kind = "curve"`): the template
// runs the whole pulse, loading and unloading (15 ms, no end at the rebound), and the validation
// set compares the plate's force, filtered at CFC 180 (the block rings at about 800 Hz), with each
// row's test mean (a ';'-separated file in ms and kN named by the column mean_file).
inline std::string crushed_block_curve_template() {
  std::string t = crushed_block_template;
  t.replace(t.find("end_time = \"40 ms\""), 18, "end_time = \"15 ms\"");
  const std::string rebound = "end_on_rebound = \"plate\"\n";
  t.erase(t.find(rebound), rebound.size());
  return t;
}

inline const char* crushed_block_curve_validation = R"(title = "crushed block curves"
data = "data.csv"
template = "curves.case.toml"
id = "id"
[parameters]
velocity = { column = "velocity_m_s", unit = "m/s", scale = -1 }
[[compare]]
kind = "curve"
name = "force"
force = "plate_block.fz"
cfc = 180
step = "0.05 ms"
mean = { file = "mean_file", x = "Time [ms]", x_unit = "ms", y = "Force [kN]", y_unit = "kN" }
)";

// The calibration set on the curve set, fitting `targets` (TOML array text).
inline std::string crushed_block_curve_calibration(const std::string& targets) {
  std::string s = crushed_block_calibration("", true);
  const std::string validation = "validation = \"block.toml\"\n";
  s.replace(s.find(validation), validation.size(),
            "validation = \"curves.toml\"\ntargets = " + targets + "\n");
  for (const std::string line : {"peak_force = { column = \"peak_force_N\", unit = \"N\" }\n",
                                 "peak_strain = { column = \"peak_strain_pct\", scale = 0.01 }\n"})
    s.erase(s.find(line), line.size());
  return s;
}

inline void write_crushed_block_curve_set(const std::filesystem::path& dir) {
  std::ofstream(dir / "curves.case.toml") << crushed_block_curve_template();
  std::ofstream(dir / "curves.toml") << crushed_block_curve_validation;
}

} // namespace blunt::testing
