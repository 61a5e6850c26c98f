#include "app/studies/validation_plots.hpp"

#include "render/plot.hpp"

#include <algorithm>
#include <iomanip>
#include <map>
#include <sstream>

namespace blunt {

namespace {

std::vector<double> scaled(const std::vector<double>& v, double factor) {
  std::vector<double> out(v.size());
  for (std::size_t i = 0; i < v.size(); ++i)
    out[i] = factor * v[i];
  return out;
}

// Per case, the simulated curve over the test mean and its corridor (ms or mm, kN).
template <class Plot>
void plot_curves(const ValidationSet& set, const Comparison& c,
                 const std::vector<ComparisonRow>& rows, Plot& plot) {
  const double x_ms = 1e3, y_kn = 1e-3; // s -> ms, m -> mm; N -> kN
  for (const ComparisonRow& r : rows) {
    if (r.comparison != c.name || !r.curve) continue;
    const size_t data_row = row_of(set, r.id);
    if (data_row >= c.curve.measured.size() || !c.curve.measured[data_row]) continue;
    const MeasuredCurves& m = *c.curve.measured[data_row];
    PlotSpec s;
    std::ostringstream rating; // rounded as in summary.md, not cut
    rating << std::fixed << std::setprecision(3) << r.curve->rating.overall;
    s.title = set.title + ": " + c.name + ", " + r.id + " (ISO/TS 18571 R = " + rating.str() +
              ", " + calibrate::iso18571_grade(r.curve->rating.overall) + ")";
    s.xlabel = c.curve.deflection ? "deflection (mm)" : "time (ms)";
    s.ylabel = "force (kN)";
    s.series.push_back(
        {m.runs > 0 ? "test mean of " + std::to_string(m.runs) + " runs" : "test mean",
         scaled(m.mean.x, x_ms), scaled(m.mean.y, y_kn)});
    if (m.corridor) {
      s.series.push_back({"test corridor, lower", scaled(m.corridor->lower.x, x_ms),
                          scaled(m.corridor->lower.y, y_kn)});
      s.series.push_back({"test corridor, upper", scaled(m.corridor->upper.x, x_ms),
                          scaled(m.corridor->upper.y, y_kn)});
    }
    s.series.push_back(
        {"blunt" + std::string(c.curve.cfc > 0
                                   ? " (CFC " + std::to_string(static_cast<int>(c.curve.cfc)) + ")"
                                   : ""),
         scaled(r.curve->simulated.x, x_ms), scaled(r.curve->simulated.y, y_kn)});
    plot(s, "curve_" + c.name + "_" + r.id);
  }
}

} // namespace

std::vector<std::string> write_validation_plots(const std::filesystem::path& dir,
                                                const ValidationSet& set,
                                                const std::vector<CaseRun>& runs,
                                                const std::vector<ComparisonRow>& rows,
                                                std::vector<std::string>& notes) {
  std::vector<std::string> written;
  if (!gnuplot_available()) {
    notes.push_back("validation plots left out: gnuplot does not run (scripts/install-deps.sh "
                    "installs gnuplot-nox)");
    return written;
  }
  std::map<std::string, std::size_t> row_of; // case id -> data row
  for (const CaseRun& r : runs)
    row_of[r.id] = r.row;
  auto plot = [&](const PlotSpec& spec, const std::string& stem) {
    try {
      std::filesystem::create_directories(dir / "figures");
      write_plot(spec, (dir / "figures" / (stem + ".png")).string(),
                 (dir / "figures" / (stem + ".svg")).string());
      written.push_back("figures/" + stem + ".png");
    } catch (const std::exception& e) {
      notes.push_back(stem + " left out: " + e.what());
    }
  };
  for (const Comparison& c : set.comparisons) {
    if (c.kind == Comparison::Kind::curve) plot_curves(set, c, rows, plot);
    PlotSeries simulated{"blunt", {}, {}, true}, seed{"seed study", {}, {}, true};
    double lo = 0, hi = 0;
    bool any = false;
    for (const ComparisonRow& r : rows) {
      if (r.comparison != c.name || !r.simulated) continue;
      simulated.x.push_back(r.measured);
      simulated.y.push_back(*r.simulated);
      if (r.seed) seed.x.push_back(r.measured), seed.y.push_back(*r.seed);
      for (double v : {r.measured, *r.simulated}) {
        lo = any ? std::min(lo, v) : v;
        hi = any ? std::max(hi, v) : v;
        any = true;
      }
    }
    if (!any) {
      notes.push_back("no plot of '" + c.name + "': no case has a simulated value");
      continue;
    }
    PlotSpec s;
    s.title = set.title + ": " + c.name + ", simulated against measured";
    s.xlabel = "measured " + c.name + " (SI)";
    s.ylabel = "simulated " + c.name + " (SI)";
    s.series.push_back(simulated);
    if (!seed.x.empty()) s.series.push_back(seed);
    s.series.push_back({"y = x", {lo, hi}, {lo, hi}});
    plot(s, "validation_" + c.name);

    for (const TemplateParameter& p : set.parameters) {
      std::vector<double> covariate;
      try {
        covariate = set.data.numbers(p.column);
      } catch (const std::exception&) {
        notes.push_back("no residual plot against '" + p.column + "': not a numeric column");
        continue;
      }
      PlotSeries residual{"simulated - measured", {}, {}, true};
      for (const ComparisonRow& r : rows)
        if (r.comparison == c.name && r.simulated && row_of.count(r.id) &&
            row_of[r.id] < covariate.size()) {
          residual.x.push_back(covariate[row_of[r.id]]);
          residual.y.push_back(*r.simulated - r.measured);
        }
      PlotSpec rs;
      rs.title = set.title + ": residual of " + c.name + " against " + p.column;
      rs.xlabel = p.column;
      rs.ylabel = "simulated - measured " + c.name + " (SI)";
      rs.series.push_back(residual);
      rs.hline = 0;
      rs.hline_label = "zero";
      plot(rs, "residual_" + c.name + "_" + p.column);
    }
  }
  return written;
}

} // namespace blunt
