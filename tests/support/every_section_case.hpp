// A case file that gives every section of a case file and every declared key (the shipped cases
// have no [settle], no .msh mesh, no sphere, no node_set, no bulk_viscosity, ...), for the
// declaration tests; its relative files are those of tests/data.
#pragma once

#include <string>

namespace blunt::testing {

inline const std::string every_section_case = R"(title = "every section"
[run]
end_time = "1 ms"
frame_interval = "0.1 ms"
history_interval = "10 us"
dt_safety = 0.8
mass_scaling_dt = "0.1 us"
bulk_viscosity = { quadratic = 1.2, linear = 0.05 }
end_on_rebound = "ball"
threads = 1
max_elements = 100000

[[material]]
name = "tissue"
law = "ogden"
density = "1 g/cm^3"
nu = 0.45
mu1 = "1 kPa"
alpha1 = 5
mu2 = "0.1 kPa"
alpha2 = -2
mu3 = "0.01 kPa"
alpha3 = 3
viscoelastic = { G1 = "0.5 kPa", beta1 = "10 1/s", G2 = "0.4 kPa", beta2 = "20 1/s", G3 = "0.3 kPa", beta3 = "30 1/s", G4 = "0.2 kPa", beta4 = "40 1/s", G5 = "0.1 kPa", beta5 = "50 1/s", G6 = "0.05 kPa", beta6 = "60 1/s", yield1 = "1 kPa", yield2 = "2 kPa", yield3 = "3 kPa", yield4 = "4 kPa", yield5 = "5 kPa", yield6 = "6 kPa" }
failure = { max_principal_strain = 0.5 }
damage = { onset_strain = 0.1, max_damage = 0.3, saturation_strain = 0.2 }

[[material]]
name = "bone"
law = "plastic_kinematic"
density = 2000
E = "11.5 GPa"
nu = 0.3
sigma_y = "88 MPa"
E_t = "1 GPa"
beta = 0.1
C = "2.5 1/s"
P = 7
failure = { plastic_strain = 0.02 }

[[material]]
name = "steel"
law = "rigid"
density = "7850 kg/m^3"

[[part]]
name = "cube"
material = "tissue"
formulation = "tet4_anp"
mesh = { file = "cube_msh22.msh", group = "cube", scale = "1 mm" }

[[part]]
name = "organ"
material = "tissue"
surface = { file = "cube_closed.obj", scale = "1 mm", element_size = "2 mm", mass = "10 g", rotate = ["10 deg", 0, 0], bottom_center = [0, 0, "1 mm"] }

[[part]]
name = "rod"
material = "bone"
shape = { kind = "cylinder", base_center = [0, 0, "-50 mm"], axis = [0, 0, 1], radius = "5 mm", height = "20 mm", element_size = "5 mm" }

[[part]]
name = "base"
material = "steel"
shape = { kind = "plate", center = [0, 0, "-60 mm"], size = ["100 mm", "100 mm", "10 mm"], element_size = "20 mm" }
rigid = { free_translation = [false, false, false], free_rotation = [false, false, false] }

[[part]]
name = "ball"
material = "steel"
shape = { kind = "sphere", center = [0, 0, "60 mm"], radius = "10 mm", element_size = "5 mm" }
rigid = { mass = "100 g", velocity = [0, 0, "-1 m/s"], angular_velocity = [0, 0, "1 1/s"], center = [0, 0, "60 mm"], inertia = ["1 kg*cm^2", "1 kg*cm^2", "1 kg*cm^2"] }
place = { above = "organ", gap = "1 mm" }

[[part]]
name = "hand"
material = "steel"
shape = { kind = "fist", center = ["200 mm", 0, 0], size = ["90 mm", "100 mm", "80 mm"], edge_radius = "20 mm", facing = [-1, 0, 0], element_size = "10 mm" }

[[part]]
name = "slab"
material = "bone"
block = { origin = ["-300 mm", 0, 0], size = ["10 mm", "10 mm", "10 mm"], divisions = [2, 2, 2] }

[[fix]]
name = "held"
node_set = "bottom"
dofs = ["z"]

[[fix]]
box = { min = ["-300 mm", 0, 0], max = ["-299 mm", "10 mm", "10 mm"] }

[[fix]]
part = "rod"
dofs = ["x", "y"]

[[initial_velocity]]
box = { min = [0, 0, 0], max = ["1 mm", "1 mm", "1 mm"] }
velocity = [0, "1 m/s", 0]

[[initial_velocity]]
node_set = "top"
velocity = [0, 0, "-1 m/s"]

[[initial_velocity]]
name = "start"
part = "rod"
velocity = [0, 0, "1 m/s"]
dofs = ["z"]

[[prescribed_velocity]]
name = "push"
part = "slab"
velocity = ["1 m/s", 0, 0]
dofs = ["x"]
rise_time = "0.1 ms"

[[prescribed_velocity]]
name = "lift"
node_set = "top"
velocity = [0, 0, "0.1 m/s"]

[gravity]
acceleration = [0, 0, "-9.81 m/s^2"]

[[contact]]
name = "ball_organ"
parts = ["ball", "organ"]
friction = { static = 0.5, dynamic = 0.4, decay = "1 s/m" }
penalty_scale = 0.2
soft = true
soft_scale = 0.2
separate = false
initial_penetration = "move"

[settle]
parts = ["organ"]
supports = ["base"]
time = "0.1 s"
damping = "50 1/s"
gravity = [0, 0, "-9.81 m/s^2"]
mass_scaling_dt = "10 us"

[[history]]
name = "tip"
node = [0, 0, "60 mm"]

[[history]]
name = "ball"
part = "ball"

[[history]]
name = "held"
boundary = "held"

[[perfusion]]
name = "blood"
part = "organ"
pressure = "1 kPa"
bulk_modulus = "100 kPa"

[[capsule]]
name = "skin"
part = "organ"
thickness = "0.02 mm"
E = "160 MPa"
density = "1.1 g/cm^3"
failure_strain = 0.3

[punch]
direction = [0, 0, -1]
speed = "6 m/s"
fist = "boxer"
fist_mass = "1 kg"
aim = [0, 0, "5 mm"]
skin = "slab"
gap = "2 mm"
friction = 0.2
element_size = "12 mm"

[injury]
organ = "organ"
strain_threshold = 0.3
element_strain_threshold = 0.35
strain_measure = "green"
min_injured_volume = "10 mm^3"
fracture_parts = ["rod", "slab"]
nearest_parts = ["ro*"]
contact_filter = 1000
pressure_p50 = "48 kPa"
pressure_slope = "1e-4 1/Pa"
)";

} // namespace blunt::testing
