#include "app/studies/verify_command.hpp"

#include "app/output/exit_codes.hpp"
#include "app/studies/verification_cases.hpp"
#include "model/core/number_text.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>

namespace blunt {
namespace {

std::string number(double v) {
  return number_text("%.4g", v);
}

const VerificationCase* find_case(std::string_view name) {
  for (const VerificationCase& c : verification_cases())
    if (c.name == name) return &c;
  return nullptr;
}

std::string case_names() {
  std::string names;
  for (const VerificationCase& c : verification_cases())
    names += (names.empty() ? "" : ", ") + std::string(c.name);
  return names;
}

} // namespace

int verify_command(const VerifyOptions& options, std::ostream& out, std::ostream& err) {
  return with_exit_codes(err, [&]() -> int {
    std::vector<const VerificationCase*> chosen;
    for (const std::string& name : options.cases) {
      const VerificationCase* c = find_case(name);
      if (!c)
        throw InputError({"blunt verify", 0, name}, "no verification case '" + name + "'",
                         "give one of: " + case_names());
      chosen.push_back(c);
    }
    if (chosen.empty())
      for (const VerificationCase& c : verification_cases())
        chosen.push_back(&c);

    size_t failed_cases = 0;
    for (const VerificationCase* c : chosen) {
      const auto start = std::chrono::steady_clock::now();
      const std::vector<VerificationCheck> checks = c->run();
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const bool passed = std::all_of(checks.begin(), checks.end(),
                                      [](const VerificationCheck& k) { return k.passed(); });
      failed_cases += !passed;
      out << (passed ? "ok   " : "FAIL ") << c->name << " (" << number(seconds)
          << " s): " << c->closed_form << "\n";
      for (const VerificationCheck& k : checks)
        out << "       " << (k.passed() ? "  " : "! ") << k.quantity << ": " << number(k.computed)
            << " " << k.unit << ", closed form " << number(k.closed_form) << "; error "
            << number(k.error()) << " of " << number(k.scale) << " " << k.unit << " (tolerance "
            << number(k.tolerance) << ")\n";
    }
    out << chosen.size() - failed_cases << " of " << chosen.size()
        << " verification cases agree with their closed forms\n";
    return failed_cases == 0 ? exit_code::ok : exit_code::failure;
  });
}

} // namespace blunt
