// Inputs must be regular files: a device, a FIFO or a folder named as an input would be read
// until memory runs out, block for ever, or fail with an unhelpful message.
#pragma once

#include <string>

namespace driftlab::io {

/// Throws InputError naming `path` unless it is (or links to) a regular file that exists.
void RequireRegularFile(const std::string& path);

/// The same test without throwing: "" when `path` is a regular file, else what is wrong.
std::string WhyNotRegularFile(const std::string& path);

}  // namespace driftlab::io
