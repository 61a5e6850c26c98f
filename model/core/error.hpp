// Error types. An InputError is raised before step 0 and carries the place in the input that is
// wrong (file, line, key) and the fix; a SolverError is raised during a run (inverted element,
// NaN, energy blow-up) and names the element, part and time.
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>

namespace blunt {

// The message with every run of non-blank characters longer than 200 cut to its first 60 and
// last 20 characters and its length: a 200 kB value pasted into a case file is named, not
// echoed whole into the terminal (a path or a key is far shorter).
inline std::string elide_long_words(const std::string& text) {
  constexpr std::size_t kLongest = 200, kHead = 60, kTail = 20;
  const auto blank = [](char c) { return c == ' ' || c == '\n' || c == '\t'; };
  std::string out;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = pos;
    while (end < text.size() && !blank(text[end]))
      ++end;
    if (end - pos > kLongest)
      out += text.substr(pos, kHead) + " ... (" + std::to_string(end - pos) + " characters) ... " +
             text.substr(end - kTail, kTail);
    else
      out.append(text, pos, end - pos);
    while (end < text.size() && blank(text[end]))
      out += text[end++];
    pos = end;
  }
  return out;
}

struct InputLocation {
  std::string file; // path of the case or mesh file, as given by the user
  int line = 0;     // 1-based; 0 when unknown
  std::string key;  // dotted key path, e.g. "material[2].E"
};

class InputError : public std::runtime_error {
public:
  InputError(InputLocation where, const std::string& what, const std::string& fix)
      : std::runtime_error(format(where, what, fix)), where_(std::move(where)), problem_(what),
        fix_(fix) {}
  const InputLocation& where() const { return where_; }
  const std::string& problem() const { return problem_; } // the sentence without the place
  const std::string& fix() const { return fix_; }

private:
  static std::string format(const InputLocation& w, const std::string& what,
                            const std::string& fix) {
    // ostringstream rather than operator+ chains: g++ 12 issues a false -Wrestrict on those.
    std::ostringstream s;
    s << (w.file.empty() ? std::string("input") : w.file);
    if (w.line > 0) s << ':' << w.line;
    if (!w.key.empty()) s << ": key '" << w.key << '\'';
    s << ": " << what;
    if (!fix.empty()) s << "\n  fix: " << fix;
    return elide_long_words(s.str());
  }
  InputLocation where_;
  std::string problem_, fix_;
};

class SolverError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

} // namespace blunt
