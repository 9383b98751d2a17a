// The figures and report.html of a comparison folder are drawn by tools/report.py with
// matplotlib (Debian's python3-matplotlib); this finds an interpreter that has it and runs it.
#pragma once

#include <string>

namespace driftlab::cli {

/// Run the report script on `dir`. Returns "" on success, else why the figures were skipped
/// (the table and CSV files do not depend on them).
std::string DrawReport(const std::string& dir);

}  // namespace driftlab::cli
