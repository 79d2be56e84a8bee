#pragma once
// Checks of option values whose failures read as one plain line: CLI11's own PositiveNumber and NonNegativeNumber
// report "Value -1 not in range 0.000000 to 179769313486231570814527..." (the whole of DBL_MAX).
#include <CLI/CLI.hpp>

namespace settle::app {

/// A finite number greater than zero: "must be a positive number, got -1".
const CLI::Validator& positiveNumber();
/// A finite number not below zero: "must be zero or a positive number, got -1".
const CLI::Validator& nonNegativeNumber();
/// A simplification target: a whole number, 4 or more (the fewest of a closed surface), or 0 where "as it is" is
/// allowed: "must be 0 (as it is) or a whole number of at least 4, got 2".
const CLI::Validator& triangleTarget(bool zero_allowed);

}  // namespace settle::app
