#include "calibrate/fidelity_correction.hpp"

namespace blunt::calibrate {

std::string_view correction_name(CorrectionKind kind) {
  return kind == CorrectionKind::ratio ? "ratio" : "none";
}

FidelityCorrection fidelity_correction(CorrectionKind kind, double fine, double coarse) {
  if (kind == CorrectionKind::none) return {};
  // A ratio keeps a positive target positive and scales its sensitivity with it; it is
  // meaningless across a sign change or from zero, where the difference is the bridge instead.
  if (coarse != 0 && (fine > 0) == (coarse > 0) && fine != 0) return {fine / coarse, 0};
  return {1, fine - coarse};
}

} // namespace blunt::calibrate
