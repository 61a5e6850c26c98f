#include "app/studies/validation_curve_set.hpp"

#include "app/case/csv_table.hpp"
#include "app/case/curve_file.hpp"
#include "app/case/toml_reader.hpp"
#include "model/core/units.hpp"

#include <map>
#include <regex>

namespace blunt {

namespace fs = std::filesystem;

namespace {

// "ms" -> 1e-3 for a unit of dimension `d` ("time" or "length" for x, "force" for y).
double unit_scale(TableReader& t, std::string_view key, Dimension d, const std::string& unit) {
  std::string error;
  const std::optional<Quantity> q = parse_quantity("1 " + unit, error);
  if (!q || !(q->dimension == d))
    t.fail(key,
           "'" + unit + "' is not a unit of " +
               (d == dim::force ? "force (N)" : (d == dim::time ? "time (s)" : "length (m)")) +
               (q ? "" : " (" + error + ")"),
           d == dim::force
               ? "write e.g. \"kN\" or \"N\""
               : (d == dim::time ? "write e.g. \"ms\" or \"s\"" : "write e.g. \"mm\" or \"cm\""));
  return q->value;
}

// mean = { file = "<data column>", x = "<file column>", x_unit = "ms", y = "...", y_unit = "kN" }
std::optional<CurveColumns> read_columns(TableReader& parent, std::string_view key,
                                         const CsvTable& data, Dimension x_dim) {
  std::optional<TableReader> t = parent.table(key);
  if (!t) return std::nullopt;
  CurveColumns c;
  c.where = parent.where(key);
  c.where.key = parent.key_path(key);
  c.file_column = t->required_string("file", "mean_file");
  if (data.column(c.file_column) < 0)
    t->fail("file", "the data table has no column '" + c.file_column + "'",
            "name the column of " + data.file + " that holds each row's curve file");
  c.x = t->required_string("x", x_dim == dim::time ? "Time [ms]" : "Deflection [cm]");
  c.y = t->required_string("y", "Force [kN]");
  c.x_scale = unit_scale(*t, "x_unit", x_dim, t->required_string("x_unit", "ms"));
  c.y_scale = unit_scale(*t, "y_unit", dim::force, t->required_string("y_unit", "kN"));
  t->check_unknown_keys();
  return c;
}

// {{column}} placeholders of a file column's name replaced by the row's values.
std::string expand(const std::string& text, const CsvTable& data, size_t row,
                   const InputLocation& where) {
  static const std::regex placeholder(R"(\{\{([A-Za-z0-9_]+)\}\})");
  std::string out;
  auto last = text.cbegin();
  for (auto it = std::sregex_iterator(text.begin(), text.end(), placeholder);
       it != std::sregex_iterator(); ++it) {
    const int column = data.column((*it)[1]);
    if (column < 0)
      throw InputError(where,
                       "placeholder {{" + (*it)[1].str() + "}} names no column of the data table",
                       "use a column of " + data.file);
    out.append(last, (*it)[0].first);
    out += data.rows[row][static_cast<size_t>(column)];
    last = (*it)[0].second;
  }
  out.append(last, text.cend());
  return out;
}

struct OpenedFile {
  CurveFile file;
  std::string path;
};

OpenedFile open(const CurveColumns& c, const CsvTable& data, size_t row, const fs::path& dir) {
  const std::string name = data.rows[row][static_cast<size_t>(data.column(c.file_column))];
  const fs::path path = (dir / name).lexically_normal();
  return {read_curve_file(path.string(), c.where), path.string()};
}

int find_column(const CurveFile& f, const std::string& name, const InputLocation& where) {
  const int k = f.column(name);
  if (k < 0) {
    std::string known;
    for (const std::string& h : f.header)
      known += (known.empty() ? "" : ", ") + h;
    throw InputError(where, "the curve file " + f.path + " has no column '" + name + "'",
                     "use one of its columns (or \"#k\" for the k-th): " + known);
  }
  return k;
}

std::vector<calibrate::Curve> pieces_of(const CurveColumns& c, const CsvTable& data, size_t row,
                                        const fs::path& dir, std::string& source) {
  const OpenedFile f = open(c, data, row, dir);
  source += (source.empty() ? "" : ", ") + f.path;
  const int x = find_column(f.file, expand(c.x, data, row, c.where), c.where);
  const int y = find_column(f.file, expand(c.y, data, row, c.where), c.where);
  std::vector<calibrate::Curve> pieces = curve_pieces(f.file, x, y, c.x_scale, c.y_scale);
  if (pieces.empty())
    throw InputError(c.where,
                     "no points in columns '" + f.file.header[x] + "' / '" + f.file.header[y] +
                         "' of " + f.path,
                     "check the columns");
  return pieces;
}

// The runs of a file whose columns are named by a pattern with '*' for the run ("R_*_t").
std::vector<calibrate::Curve> runs_of(const CurveColumns& c, const CsvTable& data, size_t row,
                                      const fs::path& dir, std::string& source) {
  const OpenedFile f = open(c, data, row, dir);
  source += (source.empty() ? "" : ", ") + f.path;
  const std::string xp = expand(c.x, data, row, c.where), yp = expand(c.y, data, row, c.where);
  const size_t star = xp.find('*');
  if (star == std::string::npos || yp.find('*') == std::string::npos)
    throw InputError(c.where, "the runs' columns need a '*' where the run's name goes",
                     "write e.g. x = \"R_*_t\", y = \"R_*_f\"");
  std::vector<calibrate::Curve> runs;
  for (const std::string& h : f.file.header) {
    if (h.size() < xp.size() - 1 || h.compare(0, star, xp, 0, star) != 0 ||
        h.compare(h.size() - (xp.size() - star - 1), std::string::npos, xp, star + 1) != 0)
      continue;
    const std::string run = h.substr(star, h.size() - (xp.size() - 1));
    std::string yname = yp;
    yname.replace(yname.find('*'), 1, run);
    const int x = f.file.column(h), y = find_column(f.file, yname, c.where);
    std::vector<calibrate::Curve> p = curve_pieces(f.file, x, y, c.x_scale, c.y_scale);
    if (!p.empty()) runs.push_back(calibrate::monotone(p.front()));
  }
  if (runs.empty())
    throw InputError(c.where, "no column of " + f.path + " matches '" + xp + "'",
                     "check the pattern");
  return runs;
}

} // namespace

CurveComparison read_curve_comparison(TableReader& t, const CsvTable& data) {
  CurveComparison c;
  const std::string x = t.string("x").value_or("time");
  if (x != "time" && x != "deflection")
    t.fail("x", "unknown abscissa '" + x + "'",
           "use \"time\" (force against time) or \"deflection\" (force against the travel since "
           "first contact)");
  c.deflection = x == "deflection";
  const Dimension x_dim = c.deflection ? dim::length : dim::time;
  if (t.holds_array("force")) {
    c.force = *t.string_list("force");
    if (c.force.size() != 3)
      t.fail("force", "expected one column or three (x, y, z)",
             "write force = \"pair.fz\" or force = [\"pair.fx\", \"pair.fy\", \"pair.fz\"]");
    c.direction = t.vector("direction", dim::none)
                      .value_or(Vec3(0, 0, 0)); // required with three columns, checked below
    if (!(c.direction.norm() > 0))
      t.fail_missing("direction", "three force columns need the direction they are projected on",
                     "write direction = [0.5, 0.866, 0] (any length; it is normalised)");
    c.direction.normalize();
    if (t.has("sign"))
      t.fail("sign", "a sign applies to one force column; three are projected on `direction`",
             "leave sign out, or reverse the direction");
  } else {
    c.force = {t.required_string("force", "plate_block.fz")};
    if (t.has("direction"))
      t.fail("direction", "a direction needs the three force columns it projects",
             "write force = [\"pair.fx\", \"pair.fy\", \"pair.fz\"], or use sign = -1");
    c.sign = t.quantity("sign", dim::none).value_or(1.0);
    if (c.sign != 1 && c.sign != -1)
      t.fail("sign", "expected 1 or -1", "write sign = -1 or leave it out");
  }
  if (c.deflection) {
    const auto columns = [&](const char* key) {
      if (!t.holds_array(key)) return std::vector<std::string>{*t.string(key)};
      std::vector<std::string> three = *t.string_list(key);
      if (three.size() != 3)
        t.fail(key, "expected one column or three (x, y, z)",
               std::string("write ") + key + " = \"impactor.uz\" or " + key +
                   " = [\"impactor.ux\", \"impactor.uy\", \"impactor.uz\"]");
      if (c.force.size() != 3)
        t.fail(key, "three columns are projected on `direction`, which needs three force columns",
               "give force three columns and a direction, or one travel column");
      return three;
    };
    if (!t.has("travel")) c.travel = {t.required_string("travel", "plate.uz")};
    c.travel = columns("travel");
    if (t.has("relative_to")) {
      c.relative_to = columns("relative_to");
      if (c.relative_to.size() != c.travel.size())
        t.fail("relative_to", "relative_to needs as many columns as travel",
               "give both one column or both three");
    }
  } else if (t.has("travel") || t.has("relative_to")) {
    t.fail(t.has("travel") ? "travel" : "relative_to", "a travel is for x = \"deflection\"",
           "remove it, or write x = \"deflection\"");
  }
  c.cfc = t.quantity("cfc", dim::none).value_or(0.0);
  if (c.cfc < 0) t.fail("cfc", "a channel class is positive", "write e.g. cfc = 600 (SAE J211)");
  // The standard's 10 kHz (0.1 ms, clause 5) for time; 0.1 mm for deflection (our choice).
  c.grid.step = t.quantity("step", x_dim).value_or(1e-4);
  if (!(c.grid.step > 0))
    t.fail("step", "the grid step must be positive", "write e.g. step = \"0.1 ms\"");
  c.grid.start = t.quantity("start", x_dim);
  c.grid.end = t.quantity("end", x_dim);
  if (c.grid.start && c.grid.end && !(*c.grid.end > *c.grid.start))
    t.fail("end", "the evaluation interval ends before it starts", "make end larger than start");
  c.mean = read_columns(t, "mean", data, x_dim);
  c.runs = read_columns(t, "runs", data, x_dim);
  if (c.mean.has_value() == c.runs.has_value())
    t.fail_missing(c.mean ? "runs" : "mean",
                   "a curve comparison needs the test mean: either `mean` or `runs`, not both",
                   "write mean = { file = \"...\", x = \"...\", x_unit = \"ms\", y = \"...\", "
                   "y_unit = \"kN\" }, or runs = { ... } with '*' in the column names");
  c.corridor = read_columns(t, "corridor", data, x_dim);
  c.lower = read_columns(t, "lower", data, x_dim);
  c.upper = read_columns(t, "upper", data, x_dim);
  if (c.lower.has_value() != c.upper.has_value())
    t.fail(c.lower ? "lower" : "upper", "a corridor given by its bounds needs both",
           "add the other of lower / upper, or give the outline as corridor = { ... }");
  if (c.corridor && c.lower)
    t.fail("corridor", "the corridor is given twice (corridor and lower/upper)", "keep one");
  t.check_unknown_keys();
  return c;
}

void load_measured_curves(CurveComparison& c, const CsvTable& data, size_t row,
                          const fs::path& set_dir) {
  MeasuredCurves m;
  if (c.mean) {
    std::vector<calibrate::Curve> p = pieces_of(*c.mean, data, row, set_dir, m.source);
    m.mean = c.deflection ? calibrate::loading_branch(p.front()) : calibrate::monotone(p.front());
  } else {
    const std::vector<calibrate::Curve> runs = runs_of(*c.runs, data, row, set_dir, m.source);
    m.runs = static_cast<int>(runs.size());
    try {
      m.mean = calibrate::mean_curve(runs, c.grid.step);
    } catch (const std::invalid_argument& e) {
      throw InputError(c.runs->where, e.what(), "check the runs' columns");
    }
  }
  if (m.mean.x.size() < 2)
    throw InputError((c.mean ? c.mean : c.runs)->where, "the test mean has fewer than 2 points",
                     "check the columns");
  try {
    if (c.corridor) {
      const std::vector<calibrate::Curve> p = pieces_of(*c.corridor, data, row, set_dir, m.source);
      m.corridor = p.size() >= 2 ? calibrate::corridor_from_bounds(p[0], p[1])
                                 : calibrate::corridor_from_outline(p[0]);
    } else if (c.lower) {
      const calibrate::Curve lo = pieces_of(*c.lower, data, row, set_dir, m.source).front();
      const calibrate::Curve hi = pieces_of(*c.upper, data, row, set_dir, m.source).front();
      m.corridor = calibrate::corridor_from_bounds(lo, hi);
    }
  } catch (const std::invalid_argument& e) {
    throw InputError((c.corridor ? c.corridor : c.lower)->where, e.what(),
                     "check the corridor's columns");
  }
  if (c.measured.size() < data.rows.size()) c.measured.resize(data.rows.size());
  c.measured[row] = std::move(m);
}

} // namespace blunt
