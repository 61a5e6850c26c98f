#include "app/studies/validation_set.hpp"

#include "app/case/toml_reader.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace blunt {

namespace fs = std::filesystem;

namespace {

std::string read_text(const fs::path& p, const InputLocation& where) {
  std::ifstream in(p, std::ios::binary);
  if (!in)
    throw InputError(where, "cannot read '" + p.string() + "'",
                     "check the path; it is relative to the validation set's directory");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string value_text(double v) {
  std::ostringstream o;
  o.precision(17);
  o << v;
  return o.str();
}

Comparison read_comparison(TableReader& t, const CsvTable& data) {
  Comparison c;
  c.name = t.required_string("name", "peak_force");
  if (t.string("kind").value_or("") == "curve") {
    c.kind = Comparison::Kind::curve;
    c.curve = read_curve_comparison(t, data);
    return c;
  }
  if (t.string("kind").value_or("") == "fractures") {
    c.kind = Comparison::Kind::fractures;
    c.fractures = read_fracture_comparison(t, data);
    return c;
  }
  c.measured_column = t.required_string("measured", "peak_force_N");
  c.seed_column = t.string("seed").value_or("");
  c.value = t.required_string("value", "impactor_kidney.fz");
  c.sign = t.quantity("sign", dim::none).value_or(1.0);
  c.measured_scale = t.quantity("measured_scale", dim::none).value_or(1.0);
  const std::string kind = t.string("kind").value_or("peak");
  for (const std::string* column : {&c.measured_column, &c.seed_column})
    if (!column->empty() && data.column(*column) < 0)
      t.fail(column == &c.measured_column ? "measured" : "seed",
             "the data table has no column '" + *column + "'", "use a column of " + data.file);
  if (kind == "peak") {
    c.kind = Comparison::Kind::peak;
  } else if (kind == "at_strain") {
    c.kind = Comparison::Kind::at_strain;
    c.travel = t.required_string("travel", "plate.uz");
    c.strain_column = t.required_string("strain", "peak_strain_pct");
    c.height_part = t.required_string("height_part", "liver");
    c.strain_scale = t.quantity("strain_scale", dim::none).value_or(1.0);
    if (data.column(c.strain_column) < 0)
      t.fail("strain", "the data table has no column '" + c.strain_column + "'",
             "use a column of " + data.file);
  } else if (kind == "peak_strain" || kind == "at_peak_compression") {
    c.kind = kind == "peak_strain" ? Comparison::Kind::peak_strain
                                   : Comparison::Kind::at_peak_compression;
    c.travel = t.required_string("travel", "plate.uz");
    c.height_part = t.required_string("height_part", "liver");
  } else {
    t.fail("kind", "unknown comparison kind '" + kind + "'",
           "use \"peak\" (largest value over the run), \"at_strain\" (value at the measured "
           "strain), \"peak_strain\" (the largest compression), \"at_peak_compression\" "
           "(value at the largest compression), \"curve\" (a force curve rated by ISO/TS "
           "18571) or \"fractures\" (the ribs broken against the tests' shares of subjects "
           "with fractures)");
  }
  t.check_unknown_keys();
  return c;
}

} // namespace

ValidationSet read_validation_set(const std::string& path) {
  ValidationSet set;
  set.file = path;
  const std::string text = read_text(path, {path, 0, ""});
  toml::table doc;
  try {
    doc = toml::parse(text, std::string_view(path));
  } catch (const toml::parse_error& e) {
    throw InputError({path, static_cast<int>(e.source().begin.line), ""},
                     "TOML syntax error: " + std::string(e.description()), "correct the syntax");
  }
  TableReader root(doc, path, "");
  const fs::path dir = fs::path(path).parent_path();
  set.title = root.string("title").value_or("");
  set.source = root.string("source").value_or("");
  const std::string data = root.required_string("data", "data/table.csv");
  set.data = read_csv((dir / data).string());
  set.template_path = (dir / root.required_string("template", "case.toml")).lexically_normal();
  set.template_text = read_text(set.template_path, root.where("template"));
  set.id_column = root.required_string("id", "id");
  if (set.data.column(set.id_column) < 0)
    root.fail("id", "the data table has no column '" + set.id_column + "'",
              "name the column that identifies each experiment");
  set.cases = root.string_list("cases").value_or(std::vector<std::string>{});
  for (const std::string& id : set.cases) {
    bool found = false;
    for (const auto& row : set.data.rows)
      found = found || row[set.data.column(set.id_column)] == id;
    if (!found)
      root.fail("cases", "no row with id '" + id + "' in " + set.data.file, "check the id");
  }
  set.seed_reported = root.string_list("seed_reported").value_or(std::vector<std::string>{});
  if (std::optional<TableReader> params = root.table("parameters")) {
    for (const std::string& name : params->keys()) {
      std::optional<TableReader> p = params->table(name);
      if (!p)
        params->fail(name, "expected a table",
                     "write " + name + " = { column = \"...\", unit = \"g\" }");
      TemplateParameter tp;
      tp.name = name;
      tp.column = p->required_string("column", "mass_g");
      tp.unit = p->string("unit").value_or("");
      tp.scale = p->quantity("scale", dim::none).value_or(1.0);
      tp.text = p->boolean("text").value_or(false);
      if (tp.text && (!tp.unit.empty() || tp.scale != 1))
        p->fail("text", "a text parameter has no unit or scale",
                "remove unit and scale, or text = true");
      if (set.data.column(tp.column) < 0)
        p->fail("column", "the data table has no column '" + tp.column + "'",
                "use a column of " + set.data.file);
      p->check_unknown_keys();
      set.parameters.push_back(tp);
    }
  }
  for (TableReader& t : root.tables("compare"))
    set.comparisons.push_back(read_comparison(t, set.data));
  if (set.comparisons.empty())
    root.fail_missing("compare", "no [[compare]] table", "say what is compared with what");
  root.check_unknown_keys();
  // The measured curves of the rows that will run, read and checked now.
  for (Comparison& c : set.comparisons)
    if (c.kind == Comparison::Kind::curve)
      for (size_t r = 0; r < set.data.rows.size(); ++r) {
        const std::string& id = set.data.rows[r][set.data.column(set.id_column)];
        if (set.cases.empty() ||
            std::find(set.cases.begin(), set.cases.end(), id) != set.cases.end())
          load_measured_curves(c.curve, set.data, r, dir);
      }

  // Every placeholder of the template must have a value.
  const std::regex placeholder(R"(\{\{([A-Za-z0-9_]+)\}\})");
  for (auto it =
           std::sregex_iterator(set.template_text.begin(), set.template_text.end(), placeholder);
       it != std::sregex_iterator(); ++it) {
    const std::string name = (*it)[1];
    bool known = name == "id" || name == "template_dir";
    for (const TemplateParameter& p : set.parameters)
      known = known || p.name == name;
    if (!known)
      throw InputError({set.template_path, 0, name}, "placeholder {{" + name + "}} has no value",
                       "add " + name +
                           " = { column = \"...\", unit = \"...\" } to [parameters] of " + path);
  }
  return set;
}

size_t row_of(const ValidationSet& set, const std::string& id) {
  const int c = set.data.column(set.id_column);
  for (size_t r = 0; r < set.data.rows.size(); ++r)
    if (set.data.rows[r][c] == id) return r;
  return set.data.rows.size();
}

std::string expand_template(const ValidationSet& set, size_t row) {
  std::string text = set.template_text;
  const auto replace_all = [&](const std::string& key, const std::string& value) {
    for (size_t at = text.find(key); at != std::string::npos;
         at = text.find(key, at + value.size()))
      text.replace(at, key.size(), value);
  };
  for (const TemplateParameter& p : set.parameters) {
    const std::string& field = set.data.rows[row][set.data.column(p.column)];
    if (p.text) {
      replace_all("{{" + p.name + "}}", field);
      continue;
    }
    const std::optional<double> v = parse_number(field);
    if (!v)
      throw InputError({set.data.file, set.data.row_lines[row], p.column},
                       "'" + field + "' is not a number", "correct the table");
    replace_all("{{" + p.name + "}}",
                "\"" + value_text(p.scale * *v) + (p.unit.empty() ? "" : " " + p.unit) + "\"");
  }
  replace_all("{{id}}", set.data.rows[row][set.data.column(set.id_column)]);
  // A template beside a set in the working directory has an empty parent path.
  const fs::path template_dir = fs::path(set.template_path).parent_path();
  replace_all("{{template_dir}}", fs::absolute(template_dir.empty() ? fs::path(".") : template_dir)
                                      .lexically_normal()
                                      .string());
  return text;
}

} // namespace blunt
