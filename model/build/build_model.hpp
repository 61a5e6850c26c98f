// Entry points of the model builders: a Case (and an optional settled geometry) in, a Model out.
#pragma once

#include "model/data/case.hpp"
#include "model/data/model.hpp"
#include "model/data/observer.hpp"
#include "model/data/summary.hpp"

#include <memory>

namespace blunt {

// Runs the settling stage of `c` (which must have one): the settle and support parts with their
// contacts, under the stage's gravity and mass damping. The observer sees its histories and
// frames. Throws InputError when the stage is unstable.
SettledGeometry settle_parts(const Case& c, Observer& observer);

// Builds and validates everything; throws InputError (file, line, key, fix) on bad input.
// A case with a [settle] stage is settled first (without outputs) unless `settled` is given.
std::shared_ptr<const Model> build_model(const Case& c);
std::shared_ptr<const Model> build_model(const Case& c, const SettledGeometry* settled);
ModelSummary summarize(const Model& m);

} // namespace blunt
