// The `mat:` key of an imu: or gnss: section (format: mat): which variable of the .mat file,
// which CSV layout its columns stand for, and where each column is (docs/mat_logs.md).
#pragma once

#include <string>
#include <vector>

#include "driftlab/io/mat_columns.h"
#include "driftlab/io/strict_yaml.h"

namespace driftlab::io {

/// Reads section.mat into *out when `format` is "mat" (then mat.variable and mat.columns are
/// required); records an error when a mat: key is given with another format. `layouts` are the
/// CSV formats mat.layout may name, the first of them the default.
void LoadMatColumns(YamlMap& section, const std::string& format,
                    const std::vector<std::string>& layouts, MatColumns* out);

}  // namespace driftlab::io
