#include "commands/cli_checks.h"

#include <cmath>
#include <cstdlib>
#include <string>

namespace settle::app {
namespace {

// The option's text as a finite number, or false (trailing text, inf and nan refused).
bool finiteNumber(const std::string& text, double& value) {
  if (text.empty()) return false;
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && std::isfinite(value);
}

CLI::Validator numberCheck(bool zero_allowed) {
  return CLI::Validator(
      [zero_allowed](std::string& text) -> std::string {
        double v = 0;
        const bool ok = finiteNumber(text, v) && (v > 0 || (zero_allowed && v == 0));
        if (ok) return {};
        return std::string(zero_allowed ? "must be zero or a positive number" : "must be a positive number") +
               ", got " + text;
      },
      zero_allowed ? "NONNEGATIVE" : "POSITIVE");
}

}  // namespace

const CLI::Validator& positiveNumber() {
  static const CLI::Validator check = numberCheck(false);
  return check;
}

const CLI::Validator& nonNegativeNumber() {
  static const CLI::Validator check = numberCheck(true);
  return check;
}

const CLI::Validator& triangleTarget(bool zero_allowed) {
  auto make = [](bool zero) {
    const std::string expected = zero ? "0 (as it is) or a whole number of at least 4" : "a whole number of at least 4";
    return CLI::Validator(
        [zero, expected](std::string& text) -> std::string {
          const bool digits =
              !text.empty() && text.size() < 10 && text.find_first_not_of("0123456789") == std::string::npos;
          const long n = digits ? std::stol(text) : -1;
          if ((zero && n == 0) || n >= 4) return {};
          return "must be " + expected + ", got " + text;
        },
        zero ? "0|N>=4" : "N>=4");
  };
  static const CLI::Validator with_zero = make(true), without = make(false);
  return zero_allowed ? with_zero : without;
}

}  // namespace settle::app
