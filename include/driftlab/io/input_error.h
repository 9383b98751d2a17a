// Bad files and bad configuration: raised in io/, caught in main, printed, exit code 2.
#pragma once

#include <stdexcept>
#include <string>

namespace driftlab {

class InputError : public std::runtime_error {
 public:
  /// `where` is "file:line" or "file: key"; `what` says what was wrong and what was expected.
  InputError(const std::string& where, const std::string& what)
      : std::runtime_error(where.empty() ? what : where + ": " + what) {}
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace driftlab
