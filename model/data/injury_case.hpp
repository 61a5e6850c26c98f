// What the [injury] section of a case asks for: which part is the organ at risk and by what
// strain threshold, which parts fracture, and the pressure reference. Read by
// app/case/case_injury.cpp from its declarations (app/case/case_keys_injury.cpp), evaluated by
// injury/injury_observer.
#pragma once

#include "model/core/error.hpp"
#include "model/core/types.hpp"

#include <optional>
#include <string>
#include <vector>

namespace blunt {

// Which scalar of the deformation gradient F is compared with the strain threshold.
//   log:         ln(lambda_max), the Hencky strain (default; what the solver's erosion uses and
//                what LS-DYNA's integrated solid strain equals when principal axes stay fixed)
//   green:       the largest eigenvalue of E = (F^T F - I) / 2
//   engineering: lambda_max - 1
// For one stretch lambda = 1.35 these read 0.300, 0.411 and 0.350: a threshold is only
// meaningful in the measure it was published in.
enum class StrainMeasure { log, green, engineering };

// The weight of distance r in the nonlocal average of the strain (injury/nonlocal_average.hpp):
//   sphere: 1 for r < R (the mean over the tissue within R)
//   bell:   (1 - r^2 / R^2)^2 for r < R (Bazant & Jirasek 2002), smooth at R, so an element
//           whose centroid moves across R between two meshes changes the average little
enum class AveragingWeight { sphere, bell };

struct InjuryCase {
  std::string organ; // part whose strain and pressure are assessed
  // Of the strain the criteria compare (averaged, below). Seed 001's 0.3 (Shigeta et al. 2009,
  // after Melvin 1973) is an element value on its fine mesh; docs/injury.md fits one for the
  // 10 mm average.
  real strain_threshold = 0.3;
  // Of the unaveraged element strain (the element_wise criteria, reported beside): seed 001's.
  real element_strain_threshold = 0.3;
  StrainMeasure measure = StrainMeasure::log;
  // m; the strain the criteria compare is averaged over this radius around each point (0: each
  // element's own strain, which sharpens as the mesh is refined; docs/injury.md)
  real averaging_radius = 0.010;
  AveragingWeight averaging_weight = AveragingWeight::sphere;
  real min_injured_volume = 0; // m^3; the guarded criterion needs this much over threshold
  InputLocation min_injured_volume_where;  // for the check against the organ's volume, once meshed
  std::vector<std::string> fracture_parts; // parts whose eroded elements are fractures
  std::vector<std::string> nearest_parts;  // parts named as nearest to the injury site
  real contact_filter_cfc = 600;           // SAE J211 class of the contact-force filter; 0: none
  real pressure_p50 = 48e3;                // Pa, 50 % risk of AIS >= 3 liver injury (Sparks 2007)
  std::optional<real> pressure_slope;      // 1/Pa, logistic slope; unknown unless the case gives it
};

} // namespace blunt
