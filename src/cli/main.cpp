// driftlab: gyro zero-drift estimation and compensation for strapdown INS from GNSS velocity.
#include <cstdio>
#include <exception>

#include "commands.h"
#include "driftlab/core/input_error.h"
#include "driftlab/io/output_dir.h"

int main(int argc, char** argv) {
  driftlab::io::InstallSignalCleanup();
  CLI::App app{
      "driftlab: estimate and compensate SINS gyro zero drifts from GNSS velocity and compare "
      "estimators on one flight"};
  app.require_subcommand(1);
  driftlab::cli::AddSimulateCommand(app);
  driftlab::cli::AddInsCommand(app);
  driftlab::cli::AddEstimateCommand(app);
  driftlab::cli::AddCompareCommand(app);
  driftlab::cli::AddBatchCommand(app);
  driftlab::cli::AddMergeCommand(app);
  driftlab::cli::AddBenchCommand(app);
  driftlab::cli::AddRefineCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  } catch (const driftlab::InputError& e) {
    std::fprintf(stderr, "driftlab: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "driftlab: failed: %s\n", e.what());
    return 1;
  }
  return 0;
}
