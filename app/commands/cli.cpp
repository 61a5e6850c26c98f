#include "app/commands/cli.hpp"

#include "app/commands/commands.hpp"
#include "app/commands/help.hpp"
#include "app/figures/render_command.hpp"
#include "app/studies/calibrate_command.hpp"
#include "app/studies/sweep_command.hpp"
#include "app/studies/validate_command.hpp"
#include "blunt_version.hpp"

#include <CLI/CLI.hpp>
#include <iostream>
#include <unistd.h>

namespace blunt {
namespace {

int run_parsed(const std::vector<std::string>& args, std::ostream& out, std::ostream& err,
               bool err_is_terminal) {
  CLI::App app{"blunt: explicit finite elements for forensic blunt-impact biomechanics", "blunt"};
  app.set_version_flag("--version", std::string(version_string) + " (" + git_hash + ")");
  app.require_subcommand(1);

  RunOptions run_options;
  CLI::App* run = app.add_subcommand("run", "run a case and write its results");
  run->add_option("case", run_options.case_path, "case file (TOML)")->required();
  run->add_option("-o,--output", run_options.output_dir,
                  "output directory (default: out/<case name>)");
  run->add_option("--threads", run_options.threads, "OpenMP threads (0: all; default: the case's)")
      ->check(CLI::NonNegativeNumber);
  run->add_flag("-q,--quiet", run_options.quiet, "no progress line, no summary");
  run->add_flag("!--no-figures", run_options.figures,
                "skip figures/ and report.html (`blunt render RESULT --figures` draws them later)");
  run->add_option("--set", run_options.overrides,
                  "KEY=VALUE: replace one key of the case before reading it, e.g. "
                  "punch.speed=\"6 m/s\" or material[liver].C10=\"7 kPa\" (repeatable)");

  std::string check_path;
  CLI::App* check =
      app.add_subcommand("check", "validate a case (parse and build) without running");
  check->add_option("case", check_path, "case file (TOML)")->required();
  std::vector<std::string> check_overrides;
  check->add_option("--set", check_overrides, "KEY=VALUE, as for run (repeatable)");
  bool check_step = false;
  check->add_flag("--step", check_step,
                  "also compute the assembled model's critical step (Lanczos on the element "
                  "pass) and where its fastest mode lives");
  int check_lanczos = 40;
  check
      ->add_option("--lanczos", check_lanczos, "Lanczos steps of --step (more: a tighter estimate)")
      ->check(CLI::Range(2, 1000));

  ValidateOptions validate_options;
  CLI::App* validate =
      app.add_subcommand("validate", "run a validation set and compare with its measurements");
  validate->add_option("set", validate_options.set_path, "validation set (TOML)")->required();
  validate->add_option("-o,--output", validate_options.output_dir,
                       "output directory (default: out/<set name>)");
  validate
      ->add_option("-j,--jobs", validate_options.jobs,
                   "cases run at once, one process each (default: one per core)")
      ->check(CLI::NonNegativeNumber);
  validate->add_option("--blunt", validate_options.executable,
                       "blunt binary that runs the cases (default: this one)");
  validate->add_option("--set", validate_options.overrides,
                       "KEY=VALUE, as for run, on every case of the set: a model variant, e.g. "
                       "material[abdominal_organs].E=\"75 kPa\" (repeatable)");

  SweepOptions sweep_options;
  CLI::App* sweep = app.add_subcommand(
      "sweep", "run a case over every combination of some of its keys' values (a sweep file)");
  sweep->add_option("sweep", sweep_options.sweep_path, "sweep file (TOML)")->required();
  sweep->add_option("-o,--output", sweep_options.output_dir,
                    "output directory (default: out/<sweep name>); rerunning resumes there");
  sweep
      ->add_option("-j,--jobs", sweep_options.jobs,
                   "cases run at once, one process each (default: the sweep file's)")
      ->check(CLI::NonNegativeNumber);
  sweep->add_option("--blunt", sweep_options.executable,
                    "blunt binary that runs the cases (default: this one)");

  RenderOptions render_options;
  CLI::App* render = app.add_subcommand(
      "render", "draw strain maps, sections, montages and animations from a run's saved frames");
  add_render_options(*render, render_options);

  CalibrateOptions calibrate_options;
  CLI::App* calibrate = app.add_subcommand(
      "calibrate", "fit the candidate effects of a calibration set to its measurements, held out");
  calibrate->add_option("set", calibrate_options.set_path, "calibration set (TOML)")->required();
  calibrate->add_option("--data", calibrate_options.data_file,
                        "measurements in the set's own CSV format, instead of its table");
  calibrate
      ->add_option("--effects", calibrate_options.effects,
                   "candidate effects to try, comma-separated (default: all of the set's)")
      ->delimiter(',');
  calibrate->add_option("-o,--output", calibrate_options.output_dir,
                        "output directory (default: out/<set name>)");
  calibrate->add_option("--cache", calibrate_options.cache_dir,
                        "folder of cached solver runs (default: <output directory>.runs)");
  calibrate
      ->add_option("-j,--jobs", calibrate_options.jobs,
                   "solver runs at once, one process each (default: one per core)")
      ->check(CLI::NonNegativeNumber);
  calibrate->add_option("--blunt", calibrate_options.executable,
                        "blunt binary that runs the cases (default: this one)");
  calibrate
      ->add_option("--levels", calibrate_options.levels,
                   "designed runs per parameter, 2 to 9 (default: the set's levels)")
      ->check(CLI::Range(2, 9));
  calibrate
      ->add_option("--max-effects", calibrate_options.max_effects,
                   "effects the loop may add, 1 or 2 (default: the set's max_effects)")
      ->check(CLI::Range(1, 2));
  calibrate
      ->add_option("--surrogate", calibrate_options.surrogate,
                   "quadratic (smooth) or piecewise_linear (follows a kink, such as a stop "
                   "that some designed runs reach); default: the set's surrogate")
      ->check(CLI::IsMember({"quadratic", "piecewise_linear"}));
  calibrate->add_option("--set", calibrate_options.overrides,
                        "KEY=VALUE, as for run, on every run of the calibration, e.g. "
                        "part[liver].surface.element_size=\"20 mm\" (repeatable)");
  calibrate->add_option("--design-set", calibrate_options.design_overrides,
                        "KEY=VALUE on the designed runs of the surrogates only, after the set's "
                        "[design] keys, e.g. part[liver].surface.element_size=\"20 mm\"; the "
                        "baseline before and the solver at the fit keep the set's resolution "
                        "(repeatable)");

  std::string topic;
  CLI::App* help =
      app.add_subcommand("help", "reference: `blunt help` lists the sections of a case file, "
                                 "`blunt help <section>` its keys");
  help->add_option("topic", topic, "a section (run, material, part, contact, ...) or materials")
      ->check(CLI::IsMember(help_topics()));

  std::vector<const char*> argv;
  for (const std::string& a : args)
    argv.push_back(a.c_str());
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e, out, err); // prints help, version or the error
    return code == 0 ? exit_code::ok : exit_code::usage;
  }

  if (run->parsed()) {
    run_options.progress = err_is_terminal && !run_options.quiet;
    return run_command(run_options, out, err);
  }
  if (render->parsed()) return render_command(render_options, out, err);
  if (check->parsed())
    return check_command(check_path, check_overrides, check_step ? check_lanczos : 0, out, err);
  if (sweep->parsed()) return sweep_command(sweep_options, out, err);
  if (validate->parsed()) return validate_command(validate_options, out, err);
  if (calibrate->parsed()) {
    for (const std::string& a : args)
      calibrate_options.command_line += (calibrate_options.command_line.empty() ? "" : " ") + a;
    return calibrate_command(calibrate_options, out, err);
  }
  if (!topic.empty()) {
    print_section_help(out, topic);
    return exit_code::ok;
  }
  print_help_index(out);
  return exit_code::ok;
}

} // namespace

int run_cli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  const bool terminal = &err == &std::cerr && isatty(STDERR_FILENO) == 1;
  try {
    return run_parsed(args.empty() ? std::vector<std::string>{"blunt"} : args, out, err, terminal);
  } catch (const std::exception& e) { // the commands catch what they expect; this is a bug
    err << "blunt: internal error: " << e.what() << '\n';
    return exit_code::failure;
  } catch (const std::string& e) { // Gmsh 4.8 throws std::string; every caller should catch it
    err << "blunt: internal error (from Gmsh): " << e << '\n';
    return exit_code::failure;
  } catch (...) { // last resort: no exception may end blunt as an abort (exit 134)
    err << "blunt: internal error: an exception of unknown type\n";
    return exit_code::failure;
  }
}

int run_cli(int argc, char** argv) {
  return run_cli(std::vector<std::string>(argv, argv + argc), std::cout, std::cerr);
}

} // namespace blunt
