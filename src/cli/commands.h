// The driftlab CLI: one function per subcommand registers its options on the app.
// The CLI is thin: parse, load, call the library, write.
#pragma once

#include <CLI/CLI.hpp>

namespace driftlab::cli {

void AddSimulateCommand(CLI::App& app);
void AddInsCommand(CLI::App& app);
void AddEstimateCommand(CLI::App& app);
void AddCompareCommand(CLI::App& app);
void AddBatchCommand(CLI::App& app);
void AddMergeCommand(CLI::App& app);
void AddBenchCommand(CLI::App& app);
void AddRefineCommand(CLI::App& app);

/// Thrown after the results are written when `compare --strict` finds a verdict that is not
/// ok: main() exits 3 without a further message.
struct StrictFailure {};

}  // namespace driftlab::cli
