// Bad files and bad configuration: raised where the input is read or checked, caught in main,
// printed, exit code 2.
#pragma once

#include <cstdio>
#include <stdexcept>
#include <string>
#include <string_view>

namespace driftlab {

class InputError : public std::runtime_error {
 public:
  /// `where` is "file:line" or "file: key"; `what` says what was wrong and what was expected.
  InputError(const std::string& where, const std::string& what)
      : std::runtime_error(where.empty() ? what : where + ": " + what) {}
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

/// A value taken from an input, quoted for a message: control characters escaped and cut to 60
/// characters, so a 1 MB field does not become 1 MB of stderr.
inline std::string QuoteForMessage(std::string_view s) {
  constexpr size_t kMax = 60;
  std::string shown;
  for (size_t i = 0; i < s.size() && i < kMax; ++i) {
    const unsigned char u = static_cast<unsigned char>(s[i]);
    if (u < 0x20 || u == 0x7f) {
      char esc[8];
      std::snprintf(esc, sizeof esc, "\\x%02x", u);
      shown += esc;
    } else {
      shown += s[i];
    }
  }
  if (s.size() > kMax) shown += "... (" + std::to_string(s.size()) + " characters)";
  return "'" + shown + "'";
}

}  // namespace driftlab
