// Words for physical dimensions in messages: "expected a pressure (Pa), got a velocity (m/s)".
#pragma once

#include "model/core/units.hpp"

#include <string>

namespace blunt {

// "a pressure (Pa)", "a velocity (m/s)", "a dimensionless number", "a quantity in m^2*kg".
std::string describe_dimension(Dimension d);

// A value a user could type for this dimension, quoted as in a case file: "\"11.5 GPa\"".
std::string example_value(Dimension d);

// A value with its SI unit for messages, shortest round-trip form: "0.01 m", "-3 Pa", "0.3".
std::string format_si(double value, Dimension d);

} // namespace blunt
