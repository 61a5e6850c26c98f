// The text of a case with the coarse BodyParts3D torso of the tests' anatomy and cache, run for
// 1 us, with further [torso] keys (or whole sections after them) appended.
#pragma once

#include <string>

namespace blunt::testing {

inline std::string torso_case_text(const std::string& extra = "") {
  return "[run]\nend_time = \"1 us\"\n[torso]\nresolution = \"coarse\"\ndata = \"" +
         std::string(BLUNT_ANATOMY_DATA_DIR) + "\"\ncache = \"" + BLUNT_TEST_CACHE + "\"\n" + extra;
}

} // namespace blunt::testing
