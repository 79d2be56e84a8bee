#pragma once
// Checks of option values whose failures read as one plain line: CLI11's own PositiveNumber and NonNegativeNumber
// report "Value -1 not in range 0.000000 to 179769313486231570814527..." (the whole of DBL_MAX).
#include <CLI/CLI.hpp>

namespace settle::app {

/// A finite number greater than zero: "must be a positive number, got -1".
const CLI::Validator& positiveNumber();
/// A finite number not below zero: "must be zero or a positive number, got -1".
const CLI::Validator& nonNegativeNumber();
/// Digits only, not all zeros: "must be a positive whole number, got 0".
const CLI::Validator& positiveWholeNumber();

}  // namespace settle::app
