#include "app/studies/calibrate_plots.hpp"

#include <fcntl.h>
#include <fstream>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace blunt {

namespace fs = std::filesystem;

namespace {

// The panel grid for n covariates: columns x rows.
std::pair<int, int> layout(size_t n) {
  const int columns = n <= 1 ? 1 : (n <= 4 ? 2 : 3);
  const int rows = static_cast<int>((n + static_cast<size_t>(columns) - 1) / columns);
  return {columns, rows};
}

// A gnuplot filter on residuals.csv: the covariate column where target, stage and model match.
std::string selected(const std::string& target, const std::string& stage, const std::string& model,
                     size_t column) {
  return "(strcol(2) eq \"" + target + "\" && strcol(3) eq \"" + stage + "\" && strcol(4) eq \"" +
         model + "\" ? column(" + std::to_string(column) + ") : NaN):7";
}

void write_script(std::ostream& gp, const CalibrationOutcome& o) {
  const std::string after = o.after_model;
  gp << "# Residual-against-covariate plots of `blunt calibrate` "
        "(app/studies/calibrate_plots.cpp), from\n"
        "# residuals.csv: before = the baseline at its start values, held out = "
     << after
     << "\n# fitted without the case.\n"
        "set terminal pngcairo size 1500,900 font \",10\"\n"
        "set datafile separator \",\"\nset termoption noenhanced\nset grid\nset key below\n";
  const auto [columns, rows] = layout(o.covariate_names.size());
  for (const std::string& t : o.targets) {
    gp << "\nset output \"residual_" << t << ".png\"\n"
       << "set multiplot layout " << rows << "," << columns << " title \"" << t
       << ": relative residual (simulated - measured) / measured, per case\"\n"
       << "set ylabel \"residual (%)\"\n";
    for (size_t c = 0; c < o.covariate_names.size(); ++c) {
      const size_t column = 8 + c; // case,target,stage,model,measured,simulated,error_pct,...
      gp << "set xlabel \"" << o.covariate_names[c] << " (" << o.covariate_units[c] << ")\"\n"
         << "plot \"residuals.csv\" skip 1 using " << selected(t, "before", "baseline", column)
         << " with points pt 7 ps 1.3 lc rgb \"#c0392b\" title \"before\", \\\n"
         << "     \"\" skip 1 using " << selected(t, "held_out", after, column)
         << " with points pt 5 ps 1.1 lc rgb \"#2471a3\" title \"held out: " << after
         << "\", \\\n     0 with lines lc rgb \"gray40\" notitle\n";
    }
    gp << "unset multiplot\n";
  }
}

} // namespace

std::string write_residual_plots(const fs::path& dir, const CalibrationOutcome& o) {
  if (o.targets.empty() || o.covariate_names.empty() || o.after_model.empty())
    return "plots: none (no covariates or no model to plot)";
  const fs::path script = fs::absolute(dir / "plots.gp");
  {
    std::ofstream gp(script);
    write_script(gp, o);
  }
  const fs::path log = fs::absolute(dir / "plots.log");
  const std::string cd = "cd '" + fs::absolute(dir).string() + "'";
  const std::string script_path = script.string();
  std::vector<char*> argv{const_cast<char*>("gnuplot"), const_cast<char*>("-e"),
                          const_cast<char*>(cd.c_str()), const_cast<char*>(script_path.c_str()),
                          nullptr};
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = -1;
  const int rc = posix_spawnp(&pid, "gnuplot", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    fs::remove(log);
    return "plots: gnuplot not found on the PATH; plots.gp is written (run `gnuplot plots.gp` "
           "in the results folder)";
  }
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    return "plots: gnuplot failed (see plots.log); plots.gp is written";
  if (fs::exists(log) && fs::file_size(log) == 0) fs::remove(log);
  std::string made;
  for (const std::string& t : o.targets)
    made += (made.empty() ? "" : ", ") + ("residual_" + t + ".png");
  return "plots: " + made;
}

} // namespace blunt
