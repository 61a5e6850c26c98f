// Two resolutions in one calibration: the designed runs of the surrogates on a coarse model (a
// coarser mesh), the runs that are reported (the baseline before, the solver at the fit) on the
// model as the set defines it. Per case and target, the coarse response is brought to the fine
// one by the correction that makes the two agree at the baseline's start values: the "scaling
// factor" of global-local approximation (Haftka, AIAA J. 29(9):1523-1525, 1991), a zeroth-order
// bridge function. It removes what the coarse mesh does to every run alike (a stiffer or a
// softer organ), not what it does to one effect more than to another; that part shows in the
// solver runs at the fit, which are fine.
#pragma once

#include <string_view>

namespace blunt::calibrate {

enum class CorrectionKind {
  ratio, // fine = (fine_0 / coarse_0) coarse, or fine = coarse + (fine_0 - coarse_0) where the
         // two baseline values differ in sign or the coarse one is zero
  none   // the coarse values taken as they are
};

std::string_view correction_name(CorrectionKind kind); // "ratio", "none"

// fine ~ scale * coarse + shift.
struct FidelityCorrection {
  double scale = 1, shift = 0;
  double operator()(double coarse) const { return scale * coarse + shift; }
};

// The correction of `kind` that maps the coarse baseline value onto the fine one.
FidelityCorrection fidelity_correction(CorrectionKind kind, double fine, double coarse);

} // namespace blunt::calibrate
