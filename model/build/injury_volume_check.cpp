#include "model/build/injury_volume_check.hpp"

#include "model/core/error.hpp"
#include "model/core/number_text.hpp"

namespace blunt {

void check_injured_volume_fits_the_organ(const Case& c, const ModelSummary& s) {
  if (!c.injury) return;
  for (const PartSummary& p : s.parts) {
    if (p.name != c.injury->organ || c.injury->min_injured_volume <= p.volume) continue;
    InputLocation where = c.injury->min_injured_volume_where;
    if (where.file.empty()) where = {c.file, 0, ""};
    where.key = "injury.min_injured_volume";
    throw InputError(
        where,
        "min_injured_volume " + number_text("%.4g", c.injury->min_injured_volume * 1e9) +
            " mm^3 is more than the whole organ '" + p.name + "' (" +
            number_text("%.4g", p.volume * 1e9) + " mm^3): the guarded criterion could never fire",
        "give a volume of a few element volumes, as seed 001's 100 mm^3, or leave it "
        "at 0");
  }
}

} // namespace blunt
