#include "app/studies/calibration_targets.hpp"

#include "app/case/toml_reader.hpp"
#include "app/studies/validation_curves.hpp"
#include "calibrate/curve_features.hpp"

#include <algorithm>
#include <cmath>

namespace blunt {

namespace {

constexpr CurveFeature features[] = {CurveFeature::peak, CurveFeature::x_of_peak,
                                     CurveFeature::area};

std::string known_targets(const ValidationSet& v) {
  std::string names;
  for (const Comparison& c : v.comparisons) {
    if (c.kind == Comparison::Kind::fractures) continue;
    if (c.kind != Comparison::Kind::curve) {
      names += (names.empty() ? "" : ", ") + c.name;
      continue;
    }
    for (const CurveFeature f : features)
      names += (names.empty() ? "" : ", ") + c.name + "." + feature_name(f, c.curve.deflection);
  }
  return names;
}

double feature_of(const calibrate::CurveFeatures& f, CurveFeature which) {
  switch (which) {
  case CurveFeature::peak:
    return f.peak;
  case CurveFeature::x_of_peak:
    return f.x_of_peak;
  case CurveFeature::area:
  case CurveFeature::none:
    break;
  }
  return f.area;
}

} // namespace

std::string feature_name(CurveFeature f, bool deflection) {
  switch (f) {
  case CurveFeature::peak:
    return "peak";
  case CurveFeature::x_of_peak:
    return deflection ? "deflection_at_peak" : "time_of_peak";
  case CurveFeature::area:
    return deflection ? "work" : "impulse";
  case CurveFeature::none:
    break;
  }
  return "";
}

std::vector<CalibrationTarget> read_targets(TableReader& root, const ValidationSet& v) {
  std::vector<CalibrationTarget> targets;
  const std::optional<std::vector<std::string>> names = root.string_list("targets");
  if (!names) {
    for (size_t k = 0; k < v.comparisons.size(); ++k)
      if (v.comparisons[k].kind != Comparison::Kind::curve &&
          v.comparisons[k].kind != Comparison::Kind::fractures)
        targets.push_back({v.comparisons[k].name, k, CurveFeature::none});
    return targets;
  }
  for (const std::string& name : *names) {
    const size_t dot = name.rfind('.');
    const std::string base = dot == std::string::npos ? name : name.substr(0, dot);
    const auto find = [&](const std::string& n) {
      return std::find_if(v.comparisons.begin(), v.comparisons.end(),
                          [&](const Comparison& c) { return c.name == n; });
    };
    CalibrationTarget t{name, 0, CurveFeature::none};
    auto it = find(name);
    if (it != v.comparisons.end() && it->kind == Comparison::Kind::fractures)
      root.fail("targets",
                "'" + name +
                    "' is a fracture comparison: a count placed among the tests' "
                    "subjects, not a value a fit can match",
                "leave it out of targets; blunt validate reports it");
    if (it != v.comparisons.end() && it->kind == Comparison::Kind::curve)
      root.fail("targets",
                "'" + name + "' is a curve comparison: a curve gives scalar targets, its features",
                "name them: " + name + ".peak, " + name + "." +
                    feature_name(CurveFeature::x_of_peak, it->curve.deflection) + ", " + name +
                    "." + feature_name(CurveFeature::area, it->curve.deflection));
    if (it == v.comparisons.end() && dot != std::string::npos) {
      it = find(base);
      if (it != v.comparisons.end() && it->kind == Comparison::Kind::curve) {
        const std::string wanted = name.substr(dot + 1);
        for (const CurveFeature f : features)
          if (wanted == feature_name(f, it->curve.deflection)) t.feature = f;
        if (t.feature == CurveFeature::none)
          root.fail("targets",
                    "the curve comparison '" + base + "' (force against " +
                        (it->curve.deflection ? "deflection" : "time") + ") has no feature '" +
                        wanted + "'",
                    "use " + base + ".peak, " + base + "." +
                        feature_name(CurveFeature::x_of_peak, it->curve.deflection) + " or " +
                        base + "." + feature_name(CurveFeature::area, it->curve.deflection));
      } else {
        it = v.comparisons.end();
      }
    }
    if (it == v.comparisons.end())
      root.fail("targets", "the validation set has no comparison '" + name + "'",
                "use one of " + known_targets(v));
    t.comparison = static_cast<size_t>(it - v.comparisons.begin());
    for (const CalibrationTarget& before : targets)
      if (before.name == name)
        root.fail("targets", "target '" + name + "' is named twice", "name each target once");
    targets.push_back(t);
  }
  return targets;
}

FeatureInterval feature_interval(const CurveComparison& c, const MeasuredCurves& m) {
  return {c.grid.start.value_or(m.mean.x.front()), c.grid.end.value_or(m.mean.x.back())};
}

std::optional<double> measured_value(const ValidationSet& v, const CalibrationTarget& t,
                                     size_t row) {
  const Comparison& c = v.comparisons[t.comparison];
  if (t.feature == CurveFeature::none)
    return c.measured_scale *
           parse_number(v.data.rows[row][v.data.column(c.measured_column)]).value_or(NAN);
  const MeasuredCurves& m = *c.curve.measured.at(row);
  const FeatureInterval i = feature_interval(c.curve, m);
  const std::optional<calibrate::CurveFeatures> f =
      calibrate::curve_features(m.mean, i.start, i.end, c.curve.grid.step);
  if (!f) return std::nullopt;
  return feature_of(*f, t.feature);
}

Simulated simulated_value(const ValidationSet& v, const CalibrationTarget& t, size_t row,
                          const CsvTable& histories, const nlohmann::json& report) {
  const Comparison& c = v.comparisons[t.comparison];
  if (t.feature == CurveFeature::none) {
    const double strain =
        c.kind == Comparison::Kind::at_strain
            ? c.strain_scale *
                  parse_number(v.data.rows[row][v.data.column(c.strain_column)]).value_or(0)
            : 0;
    return evaluate(c, histories, report, strain);
  }
  Simulated s;
  const FeatureInterval i = feature_interval(c.curve, *c.curve.measured.at(row));
  calibrate::Curve curve;
  try {
    curve = simulated_curve(c.curve, histories);
  } catch (const InputError& e) {
    s.note = e.what();
    return s;
  }
  if (const std::optional<calibrate::CurveFeatures> f =
          calibrate::curve_features(curve, i.start, i.end, c.curve.grid.step))
    s.value = feature_of(*f, t.feature);
  else
    s.note = "the simulated curve does not cover a step of the interval";
  return s;
}

std::vector<RunCurve> rate_run_curves(const ValidationSet& v, size_t row,
                                      const CsvTable& histories) {
  std::vector<RunCurve> out;
  for (size_t k = 0; k < v.comparisons.size(); ++k) {
    const Comparison& c = v.comparisons[k];
    if (c.kind != Comparison::Kind::curve || row >= c.curve.measured.size() ||
        !c.curve.measured[row])
      continue;
    RunCurve r;
    r.comparison = k;
    r.measured_peak = calibrate::peak(c.curve.measured[row]->mean);
    try {
      const CurveEvaluation e = evaluate_curve(c.curve, *c.curve.measured[row], histories);
      r.note = e.note;
      if (e.outcome) {
        r.rating = e.outcome->rating.overall;
        r.simulated_peak = e.outcome->simulated_peak;
      }
    } catch (const InputError& e) {
      r.note = e.what();
    }
    out.push_back(r);
  }
  return out;
}

} // namespace blunt
