#pragma once
// The one exception type settle throws. Messages name the file (or input) and the problem, on one line.
#include <stdexcept>
#include <string>

namespace settle {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace settle
