// The InputError a call throws, for tests of error messages; a failure when it throws none.
#pragma once

#include "model/core/error.hpp"

#include <gtest/gtest.h>

namespace blunt::testing {

template <class F> InputError input_error(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError thrown";
  return InputError({}, "", "");
}

} // namespace blunt::testing
