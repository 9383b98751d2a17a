// printf-style formatting into a std::string, for the human-readable notes and summaries of the
// estimators. The format is checked against the arguments at compile time (a "%ld" given a
// double once printed garbage epoch counts), and the result is not truncated.
#pragma once

#include <string>

namespace driftlab {

#if defined(__GNUC__) || defined(__clang__)
__attribute__((format(printf, 1, 2)))
#endif
std::string
Format(const char* fmt, ...);

}  // namespace driftlab
