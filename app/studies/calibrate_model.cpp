#include "app/studies/calibrate_model.hpp"

#include "calibrate/surrogate.hpp"

#include <algorithm>
#include <cmath>

namespace blunt {

CalibrationModel make_model(const CalibrationSet& set,
                            const std::vector<const EffectSpec*>& effects, int levels) {
  CalibrationModel m;
  m.name = "baseline";
  m.parts.push_back(&set.baseline);
  for (const EffectSpec* e : effects) {
    m.parts.push_back(e);
    m.name += " + " + e->name;
  }
  for (const EffectSpec* p : m.parts)
    m.parameters.insert(m.parameters.end(), p->parameters.begin(), p->parameters.end());
  const size_t d = m.parameters.size();
  if (d == 0) {
    m.design = {{}};
  } else {
    const int l = levels > 0 ? levels : (d == 1 ? 5 : 3);
    m.design = calibrate::grid_design(d, l);
  }
  return m;
}

std::vector<double> parameter_values(const CalibrationModel& m, const std::vector<double>& u) {
  std::vector<double> v;
  for (size_t k = 0; k < m.parameters.size(); ++k)
    v.push_back(calibrate::value_at(m.parameters[k], u[k]));
  return v;
}

std::vector<CaseOverride> model_overrides(const CalibrationModel& m,
                                          const std::vector<double>& values) {
  std::vector<CaseOverride> out;
  size_t at = 0;
  for (const EffectSpec* p : m.parts) {
    const std::vector<double> own(values.begin() + static_cast<long>(at),
                                  values.begin() + static_cast<long>(at + p->parameters.size()));
    at += p->parameters.size();
    for (const CaseOverride& o : effect_overrides(*p, own))
      out.push_back(o);
  }
  return out;
}

void register_design(CalibrationModel& m, CalibrationRuns& runs, const std::vector<size_t>& rows,
                     const std::vector<CaseOverride>& resolution) {
  for (const std::vector<double>& u : m.design) {
    std::vector<CaseOverride> o = resolution;
    for (CaseOverride& own : model_overrides(m, parameter_values(m, u)))
      o.push_back(std::move(own));
    std::vector<size_t> slot;
    for (const size_t row : rows)
      slot.push_back(runs.add(row, o));
    m.runs.push_back(slot);
  }
}

void analyse_model(CalibrationModel& m, const CalibrationRuns& runs,
                   const std::vector<size_t>& used,
                   const std::vector<std::vector<double>>& measured,
                   const std::vector<std::vector<calibrate::FidelityCorrection>>& correction,
                   calibrate::SurrogateKind choice) {
  using calibrate::SurrogateKind;
  const size_t d = m.parameters.size();
  const size_t targets = measured.empty() ? 0 : measured.front().size();
  // values[case][target]: the designed runs' results at the set's resolution. Both kinds' held-out
  // errors, relative to the measured value, are reported, so that the other kind's can be seen.
  std::vector<std::vector<std::vector<double>>> values(used.size());
  std::vector<std::optional<double>> own, other;
  const SurrogateKind other_kind = choice == SurrogateKind::quadratic
                                       ? SurrogateKind::piecewise_linear
                                       : SurrogateKind::quadratic;
  for (size_t c = 0; c < used.size(); ++c)
    for (size_t t = 0; t < targets; ++t) {
      std::vector<double>& v = values[c].emplace_back();
      for (size_t k = 0; k < m.design.size(); ++k)
        v.push_back(correction[c][t](*runs[m.runs[k][used[c]]].targets[t]));
      for (const auto& [kind, all] : {std::pair{choice, &own}, std::pair{other_kind, &other}})
        for (std::optional<double> e : calibrate::held_out_errors(kind, m.design, v))
          all->push_back(e ? std::optional(*e / std::abs(measured[c][t])) : std::nullopt);
    }
  m.surrogate = choice;
  // NaN where the kind has no point to check (3 levels of one parameter for the quadratic).
  m.surrogate_error = calibrate::largest_error(own).value_or(NAN);
  m.other_surrogate_error = calibrate::largest_error(other).value_or(NAN);
  // surrogate[case][target]; with no parameter, the single run's value.
  std::vector<std::vector<calibrate::Surrogate>> surrogate(used.size());
  for (size_t c = 0; c < used.size(); ++c)
    for (size_t t = 0; t < targets; ++t)
      surrogate[c].emplace_back(m.surrogate, m.design, values[c][t]); // d = 0: a constant
  calibrate::FitProblem p;
  p.parameters = d;
  p.measured = measured;
  p.predict = [&](size_t c, size_t t, std::span<const double> u) { return surrogate[c][t](u); };
  p.starts = m.design;
  if (d > 0) {
    std::vector<double> start;
    for (const calibrate::Parameter& q : m.parameters)
      start.push_back(calibrate::unit_coordinate(q, q.start));
    p.starts.insert(p.starts.begin(), start);
  }
  m.cv = calibrate::leave_one_out(p);
  m.fitted = parameter_values(m, m.cv.all.u);
  m.standard_error.clear();
  for (size_t k = 0; k < d; ++k) {
    // Delta method from unit coordinates: dv/du = (upper - lower), or v ln(upper / lower).
    const calibrate::Parameter& q = m.parameters[k];
    const double slope =
        q.log_scale ? m.fitted[k] * std::log(q.upper / q.lower) : q.upper - q.lower;
    m.standard_error.push_back(slope * m.cv.jackknife_se_u[k]);
  }
  m.analysed = true;
  m.fitted_errors.clear();
  for (size_t c = 0; c < used.size(); ++c)
    m.fitted_errors.push_back(calibrate::relative_errors(p, c, m.cv.all.u));
}

} // namespace blunt
