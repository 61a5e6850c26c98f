// The exit codes of a subcommand's errors, in one place (README, "Exit codes"): an input error
// (`InputErrorType`, the command's own kind of bad input) prints its message and gives
// exit_code::input (2); any other exception gives exit_code::failure (4). Every command that
// runs without a partial output on error runs its body through it.
#pragma once

#include "app/cli.hpp"
#include "model/core/error.hpp"

#include <exception>
#include <ostream>

namespace blunt {

template <class InputErrorType = InputError, class Body>
int with_exit_codes(std::ostream& err, Body&& body) {
  try {
    return body();
  } catch (const InputErrorType& e) {
    err << "error: " << e.what() << '\n';
    return exit_code::input;
  } catch (const std::exception& e) {
    err << "error: " << e.what() << '\n';
    return exit_code::failure;
  }
}

} // namespace blunt
