#include "app/studies/sweep_table.hpp"

#include "model/core/units.hpp"

#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

namespace blunt {

namespace fs = std::filesystem;

namespace {

using json = nlohmann::json;

std::string fixed(double v, int digits) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

const json* at(const json& j, std::initializer_list<const char*> path) {
  const json* p = &j;
  for (const char* k : path) {
    if (!p->is_object() || !p->contains(k) || (*p)[k].is_null()) return nullptr;
    p = &(*p)[k];
  }
  return p;
}

std::string number_or_dash(const json& report, std::initializer_list<const char*> path,
                           double scale, int digits) {
  const json* v = at(report, path);
  return v && v->is_number() ? fixed(v->get<double>() * scale, digits) : "-";
}

// The contact pairs of all reports, in the order they first appear.
std::vector<std::string> contact_pairs(const std::vector<SweepRow>& rows) {
  std::vector<std::string> pairs;
  for (const SweepRow& r : rows)
    if (const json* peaks = at(r.report, {"injury", "contact_peaks"}))
      for (const auto& [name, _] : peaks->items())
        if (std::find(pairs.begin(), pairs.end(), name) == pairs.end()) pairs.push_back(name);
  return pairs;
}

// What the case kept of its frames ([run] frames): "all 101", "4 of 101", "none".
std::string frames_kept(const json& report) {
  const json* count = at(report, {"outputs", "frame_count"});
  if (!count || !count->is_number()) return "-";
  if (const json* written = at(report, {"outputs", "frames_kept", "written"}))
    return std::to_string(count->get<long>()) + " of " + std::to_string(written->get<long>());
  return count->get<long>() == 0 ? "none" : "all " + std::to_string(count->get<long>());
}

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> cells;
};

Table make_table(const Sweep& sweep, const std::vector<SweepRow>& rows) {
  Table t;
  for (const SweepAxis& a : sweep.axes)
    t.header.push_back(a.key);
  const std::vector<std::string> pairs = contact_pairs(rows);
  for (const char* h : {"momentum (kg m/s)", "injury time (ms)", "MPS at injury", "peak MPS",
                        "peak MPS before a released node", "first released node (ms)",
                        "guarded injury time (ms)", "peak organ pressure (kPa)"})
    t.header.push_back(h);
  for (const std::string& p : pairs)
    t.header.push_back(p + " peak force (N)");
  for (const char* h : {"fracture", "frames kept", "status", "wall (s)"})
    t.header.push_back(h);
  for (const SweepRow& r : rows) {
    std::vector<std::string> c = r.sweep_case->labels;
    const json& j = r.report;
    c.push_back(number_or_dash(j, {"punch", "momentum_kg_m_s"}, 1, 2));
    const json* injured = at(j, {"injury", "organ", "injured"});
    const bool has_injury = at(j, {"injury"}) != nullptr;
    c.push_back(!has_injury ? "-"
                : injured && injured->get<bool>()
                    ? number_or_dash(j, {"injury", "organ", "injury_time_s"}, 1e3, 2)
                    : "no injury");
    c.push_back(number_or_dash(j, {"injury", "organ", "strain_at_injury"}, 1, 3));
    c.push_back(number_or_dash(j, {"injury", "organ", "peak_strain"}, 1, 3));
    c.push_back(number_or_dash(j, {"injury", "organ", "peak_strain_before_release"}, 1, 3));
    c.push_back(number_or_dash(j, {"injury", "organ", "first_release_time_s"}, 1e3, 2));
    c.push_back(number_or_dash(j, {"injury", "organ", "guarded", "injury_time_s"}, 1e3, 2));
    c.push_back(number_or_dash(j, {"injury", "organ", "peak_pressure_pa"}, 1e-3, 1));
    for (const std::string& p : pairs) {
      const json* peaks = at(j, {"injury", "contact_peaks"});
      c.push_back(peaks && peaks->contains(p) ? fixed((*peaks)[p]["peak_force_n"].get<double>(), 1)
                                              : "-");
    }
    const json* fractures = at(j, {"injury", "fractures"});
    c.push_back(!fractures ? "-"
                : fractures->empty()
                    ? "no"
                    : (*fractures)[0]["part"].get<std::string>() + " at " +
                          fixed((*fractures)[0]["time_s"].get<double>() * 1e3, 2) + " ms");
    c.push_back(frames_kept(j));
    c.push_back(r.status);
    c.push_back(fixed(r.wall_seconds, 1));
    t.cells.push_back(std::move(c));
  }
  return t;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (const char c : s)
    q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

double speed_value(const std::string& label) {
  std::string error;
  if (const auto q = parse_quantity(label, error)) return q->value;
  return std::stod(label);
}

// "Lowest injurious speed" per combination of the other axes, when one axis is a speed.
std::string lowest_injurious_speeds(const Sweep& sweep, const std::vector<SweepRow>& rows) {
  std::size_t speed_axis = sweep.axes.size();
  for (std::size_t a = 0; a < sweep.axes.size(); ++a)
    if (sweep.axes[a].key.ends_with("speed")) speed_axis = a;
  if (speed_axis == sweep.axes.size()) return "";
  std::map<std::string, std::pair<double, std::string>> lowest; // others -> (speed, label)
  std::vector<std::string> order;
  for (const SweepRow& r : rows) {
    std::string others;
    for (std::size_t a = 0; a < sweep.axes.size(); ++a)
      if (a != speed_axis) others += (others.empty() ? "" : ", ") + r.sweep_case->labels[a];
    if (!lowest.count(others)) {
      lowest[others] = {std::numeric_limits<double>::infinity(), "none in the sweep"};
      order.push_back(others);
    }
    const json* injured = at(r.report, {"injury", "organ", "injured"});
    if (!injured || !injured->get<bool>()) continue;
    const std::string& label = r.sweep_case->labels[speed_axis];
    const double v = speed_value(label);
    if (v < lowest[others].first) lowest[others] = {v, label};
  }
  std::ostringstream md;
  md << "\n## Lowest injurious " << sweep.axes[speed_axis].key << "\n\n| "
     << (order.size() == 1 && order[0].empty() ? "all" : "case")
     << " | lowest injurious |\n|---|---|\n";
  for (const std::string& k : order)
    md << "| " << (k.empty() ? "all" : k) << " | " << lowest[k].second << " |\n";
  return md.str();
}

void write_atomically(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary);
    f << text;
    if (!f) throw std::runtime_error("cannot write " + tmp.string());
  }
  fs::rename(tmp, path);
}

} // namespace

std::string sweep_markdown(const Sweep& sweep, const std::vector<SweepRow>& rows) {
  const Table t = make_table(sweep, rows);
  std::ostringstream md;
  md << "|";
  for (const std::string& h : t.header)
    md << ' ' << h << " |";
  md << "\n|";
  for (std::size_t k = 0; k < t.header.size(); ++k)
    md << "---|";
  md << '\n';
  for (const auto& row : t.cells) {
    md << "|";
    for (const std::string& c : row)
      md << ' ' << c << " |";
    md << '\n';
  }
  return md.str();
}

void write_sweep_results(const fs::path& dir, const Sweep& sweep,
                         const std::vector<SweepRow>& rows) {
  const Table t = make_table(sweep, rows);
  std::ostringstream csv;
  for (std::size_t k = 0; k < t.header.size(); ++k)
    csv << (k ? "," : "") << csv_field(t.header[k]);
  csv << ",case\n";
  for (std::size_t r = 0; r < t.cells.size(); ++r) {
    for (std::size_t k = 0; k < t.cells[r].size(); ++k)
      csv << (k ? "," : "") << csv_field(t.cells[r][k]);
    csv << ',' << csv_field(rows[r].sweep_case->id) << '\n';
  }
  write_atomically(dir / "sweep.csv", csv.str());
  write_atomically(dir / "sweep.md", "# " + sweep.title + "\n\nBase case `" + sweep.base_case +
                                         "`, " + std::to_string(rows.size()) + " cases.\n\n" +
                                         sweep_markdown(sweep, rows) +
                                         lowest_injurious_speeds(sweep, rows));
  json cases = json::array();
  for (const SweepRow& r : rows) {
    json overrides = json::object();
    for (const CaseOverride& o : r.sweep_case->overrides)
      overrides[o.key] = o.value;
    cases.push_back(
        {{"id", r.sweep_case->id},
         {"overrides", overrides},
         {"status", r.status},
         {"case_sha256", r.sweep_case->case_sha256},
         {"content_sha256", r.sweep_case->content_key},
         {"injury_summary",
          at(r.report, {"injury", "summary"}) ? r.report["injury"]["summary"] : json(nullptr)}});
  }
  write_atomically(
      dir / "sweep.json",
      json{{"title", sweep.title}, {"base_case", sweep.base_case}, {"cases", cases}}.dump(2));
}

} // namespace blunt
