// The [run] and [run.bulk_viscosity] declarations live in app/run_settings.cpp, one row per key
// (name, unit, range, default, description); they are reached through app/case_keys.hpp
// run_keys() and bulk_viscosity_keys().
#pragma once

#include "app/case_keys.hpp"
