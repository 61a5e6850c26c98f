#include "app/validate_command.hpp"

#include "app/case_file.hpp"
#include "app/cli.hpp"
#include "app/output_dir.hpp"
#include "app/report.hpp"
#include "app/validation_metrics.hpp"
#include "app/validation_set.hpp"
#include "blunt_version.hpp"

#include <chrono>
#include <cmath>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <spawn.h>
#include <sstream>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

extern char** environ;

namespace blunt {

namespace fs = std::filesystem;

namespace {

struct CaseRun {
  std::string id;
  size_t row = 0;
  fs::path input, output, log;
  pid_t pid = -1;
  int exit_status = -1;
  double wall_seconds = 0;
  std::chrono::steady_clock::time_point started;
};

pid_t spawn_case(const std::string& exe, CaseRun& run) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, run.log.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  std::vector<std::string> args{"blunt",     "run", run.input.string(), "-o", run.output.string(),
                                "--threads", "1",   "--quiet"};
  std::vector<char*> argv;
  for (std::string& a : args)
    argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, exe.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return rc == 0 ? pid : -1;
}

// Runs the cases, `jobs` at a time, and records each exit status and wall time.
void run_all(const std::string& exe, std::vector<CaseRun>& runs, int jobs, std::ostream& out) {
  size_t next = 0, running = 0, done = 0;
  std::map<pid_t, size_t> by_pid;
  while (done < runs.size()) {
    while (running < static_cast<size_t>(jobs) && next < runs.size()) {
      CaseRun& r = runs[next++];
      r.started = std::chrono::steady_clock::now();
      r.pid = spawn_case(exe, r);
      if (r.pid < 0) {
        r.exit_status = exit_code::failure;
        std::ofstream(r.log) << "blunt validate: could not start " << exe << '\n';
        out << "  " << r.id << ": could not start " << exe << '\n';
        ++done;
        continue;
      }
      by_pid[r.pid] = next - 1;
      ++running;
    }
    if (running == 0) continue;
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) break;
    const auto it = by_pid.find(pid);
    if (it == by_pid.end()) continue;
    CaseRun& r = runs[it->second];
    r.exit_status = WIFEXITED(status) ? WEXITSTATUS(status) : exit_code::failure;
    r.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - r.started).count();
    --running;
    ++done;
    out << "  " << r.id << ": "
        << (r.exit_status == 0 ? "done" : "FAILED (exit " + std::to_string(r.exit_status) + ")")
        << " in " << std::fixed << std::setprecision(1) << r.wall_seconds << " s\n"
        << std::defaultfloat << std::flush;
  }
}

struct Row {
  std::string id, comparison, note;
  double measured = NAN;
  std::optional<double> simulated, seed;
};

std::optional<double> error_pct(const std::optional<double>& sim, double measured) {
  if (!sim) return std::nullopt;
  return 100 * (*sim - measured) / measured;
}

struct Stats {
  int n = 0;
  double mean_signed = 0, mean_abs = 0, rms = 0;
};

Stats stats_of(const std::vector<double>& errors) {
  Stats s;
  s.n = static_cast<int>(errors.size());
  for (const double e : errors) {
    s.mean_signed += e / s.n;
    s.mean_abs += std::abs(e) / s.n;
    s.rms += e * e / s.n;
  }
  s.rms = std::sqrt(s.rms);
  return s;
}

std::string fixed(std::optional<double> v, int digits) {
  if (!v) return "-";
  std::ostringstream o;
  o << std::fixed << std::setprecision(digits) << *v;
  return o.str();
}

} // namespace

int validate_command(const ValidateOptions& options, std::ostream& out, std::ostream& err) {
  try {
    const ValidationSet set = read_validation_set(options.set_path);
    OutputDirectory dir(options.output_dir.empty()
                            ? fs::path("out") / fs::path(options.set_path).stem()
                            : fs::path(options.output_dir));
    dir.check_replaceable();
    std::vector<CaseRun> runs;
    for (size_t r = 0; r < set.data.rows.size(); ++r) {
      const std::string id = set.data.rows[r][set.data.column(set.id_column)];
      if (!set.cases.empty() &&
          std::find(set.cases.begin(), set.cases.end(), id) == set.cases.end())
        continue;
      // Parse every expanded case before anything runs, so that a template error stops the set
      // at once and names the template's line.
      parse_case_text(expand_template(set, r), set.template_path);
      CaseRun run;
      run.id = id;
      run.row = r;
      runs.push_back(run);
    }
    const fs::path stage = dir.begin();
    fs::create_directories(stage / "inputs");
    fs::create_directories(stage / "cases");
    for (CaseRun& r : runs) {
      r.input = stage / "inputs" / (r.id + ".toml");
      r.output = stage / "cases" / r.id;
      r.log = stage / "cases" / (r.id + ".log");
      std::ofstream(r.input) << expand_template(set, r.row);
    }
    // /proc/self/exe names this process's own binary even if it was rebuilt meanwhile.
    const std::string exe = options.executable.empty() ? "/proc/self/exe" : options.executable;
    const int jobs = options.jobs > 0
                         ? options.jobs
                         : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
    out << set.title << ": " << runs.size() << " cases, " << jobs << " at a time\n";
    const auto start = std::chrono::steady_clock::now();
    run_all(exe, runs, jobs, out);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    // Compare.
    std::vector<Row> rows;
    bool all_completed = true;
    for (const CaseRun& r : runs) {
      std::optional<CsvTable> histories;
      nlohmann::json report;
      if (fs::exists(r.output / "histories.csv"))
        histories = read_csv((r.output / "histories.csv").string());
      if (fs::exists(r.output / "report.json")) std::ifstream(r.output / "report.json") >> report;
      if (r.exit_status != 0) all_completed = false;
      for (const Comparison& c : set.comparisons) {
        Row row;
        row.id = r.id;
        row.comparison = c.name;
        row.measured = *parse_number(set.data.rows[r.row][set.data.column(c.measured_column)]);
        if (!c.seed_column.empty())
          row.seed = parse_number(set.data.rows[r.row][set.data.column(c.seed_column)]);
        if (r.exit_status != 0) {
          row.note =
              "run failed (exit " + std::to_string(r.exit_status) + ", see cases/" + r.id + ".log)";
        } else if (histories) {
          const double strain =
              c.kind == Comparison::Kind::at_strain
                  ? c.strain_scale *
                        *parse_number(set.data.rows[r.row][set.data.column(c.strain_column)])
                  : 0;
          const Simulated s = evaluate(c, *histories, report, strain);
          row.simulated = s.value;
          row.note = s.note;
        }
        rows.push_back(row);
      }
    }

    // Table and summary.
    std::ostringstream md, csv;
    csv << "case,comparison,measured,simulated,error_pct,seed_simulated,seed_error_pct,note\n";
    md << "# " << set.title << "\n\n";
    if (!set.source.empty()) md << "Measurements: " << set.source << "\n\n";
    md << "| case | comparison | measured | blunt | error % | seed LS-DYNA | seed error % | note "
          "|\n"
          "|---|---|---:|---:|---:|---:|---:|---|\n";
    nlohmann::ordered_json summary = nlohmann::ordered_json::array();
    for (const Comparison& c : set.comparisons) {
      std::vector<double> ours, seeds, seeds_same;
      for (const Row& row : rows) {
        if (row.comparison != c.name) continue;
        const std::optional<double> e = error_pct(row.simulated, row.measured);
        const std::optional<double> se =
            row.seed ? error_pct(row.seed, row.measured) : std::nullopt;
        if (e) ours.push_back(*e);
        if (se) seeds.push_back(*se);
        csv << row.id << ',' << c.name << ',' << row.measured << ',' << fixed(row.simulated, 3)
            << ',' << fixed(e, 2) << ',' << fixed(row.seed, 3) << ',' << fixed(se, 2) << ",\""
            << row.note << "\"\n";
        md << "| " << row.id << " | " << c.name << " | " << fixed(row.measured, 0) << " | "
           << fixed(row.simulated, 0) << " | " << fixed(e, 1) << " | " << fixed(row.seed, 0)
           << " | " << fixed(se, 1) << " | " << row.note << " |\n";
      }
      const Stats s = stats_of(ours), ss = stats_of(seeds);
      summary.push_back({{"comparison", c.name},
                         {"cases", s.n},
                         {"mean_signed_error_pct", s.mean_signed},
                         {"mean_absolute_error_pct", s.mean_abs},
                         {"rms_error_pct", s.rms},
                         {"seed_cases", ss.n},
                         {"seed_mean_signed_error_pct", ss.mean_signed},
                         {"seed_mean_absolute_error_pct", ss.mean_abs},
                         {"seed_rms_error_pct", ss.rms}});
    }
    md << "\n## Summary\n\n| comparison | cases | mean signed % | mean absolute % | RMS % | seed "
          "cases | seed mean signed % | seed mean absolute % | seed RMS % |\n"
          "|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const auto& s : summary) {
      const bool seed = s["seed_cases"].get<int>() > 0;
      const auto seed_stat = [&](const char* key) {
        return seed ? fixed(s[key].get<double>(), 1) : std::string("-");
      };
      md << "| " << s["comparison"].get<std::string>() << " | " << s["cases"] << " | "
         << fixed(s["mean_signed_error_pct"].get<double>(), 1) << " | "
         << fixed(s["mean_absolute_error_pct"].get<double>(), 1) << " | "
         << fixed(s["rms_error_pct"].get<double>(), 1) << " | " << s["seed_cases"] << " | "
         << seed_stat("seed_mean_signed_error_pct") << " | "
         << seed_stat("seed_mean_absolute_error_pct") << " | " << seed_stat("seed_rms_error_pct")
         << " |\n";
    }
    if (!set.seed_reported.empty()) {
      md << "\nThe seed study's own figures, as published:\n\n";
      for (const std::string& line : set.seed_reported)
        md << "- " << line << "\n";
    }
    md << "\nWall time for the set: " << fixed(wall, 1) << " s (" << jobs
       << " processes, 1 thread each).\n";
    std::ofstream(stage / "validation.csv") << csv.str();
    std::ofstream(stage / "summary.md") << md.str();
    nlohmann::ordered_json report{{"set", set.file},
                                  {"title", set.title},
                                  {"template", set.template_path},
                                  {"cases", runs.size()},
                                  {"wall_seconds", wall},
                                  {"jobs", jobs},
                                  {"summary", summary},
                                  {"provenance", {{"version", version_string}, {"git", git_hash}}}};
    nlohmann::ordered_json per_case = nlohmann::ordered_json::array();
    for (const CaseRun& r : runs)
      per_case.push_back(
          {{"id", r.id}, {"exit_status", r.exit_status}, {"wall_seconds", r.wall_seconds}});
    report["runs"] = per_case;
    write_json_file((stage / "report.json").string(), report);
    dir.commit();
    out << md.str() << "results: " << dir.final_dir().string()
        << "/ (summary.md, validation.csv, report.json, cases/)\n";
    return all_completed ? exit_code::ok : exit_code::unstable;
  } catch (const InputError& e) {
    err << "error: " << e.what() << '\n';
    return exit_code::input;
  } catch (const std::exception& e) {
    err << "error: " << e.what() << '\n';
    return exit_code::failure;
  }
}

} // namespace blunt
