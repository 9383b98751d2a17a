// driftlab: gyro zero-drift estimation and compensation for strapdown INS from GNSS velocity.
#include <climits>
#include <cstdio>
#include <exception>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "commands.h"
#include "driftlab/core/input_error.h"
#include "driftlab/io/output_dir.h"

int main(int argc, char** argv) {
#if defined(__GLIBC__)
  // Freed memory stays with the process for reuse instead of going back to the kernel: the
  // smoother builds and solves a problem of the same size in every relinearisation (Ceres
  // allocates its Jacobian, normal equations and factor anew each time), and faulting those
  // pages in again and again took about a third of the CPU time of a 1-hour compare on this
  // 2-core VM (164 k -> 58 k page faults, 5.0 -> 3.5 s of CPU, the same peak RSS).
  mallopt(M_MMAP_THRESHOLD, INT_MAX);
  mallopt(M_TRIM_THRESHOLD, INT_MAX);
#endif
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
  using driftlab::io::ExitStatus;
  using driftlab::io::Interrupted;
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return ExitStatus(app.exit(e));
  } catch (const CLI::CallForAllHelp& e) {
    return ExitStatus(app.exit(e));
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return ExitStatus(2);
  } catch (const driftlab::cli::StrictFailure&) {
    return ExitStatus(3);
  } catch (const driftlab::InputError& e) {
    // A signal removes the unfinished results under the writers: their failures are not news.
    if (!Interrupted()) std::fprintf(stderr, "driftlab: error: %s\n", e.what());
    return ExitStatus(2);
  } catch (const std::exception& e) {
    if (!Interrupted()) std::fprintf(stderr, "driftlab: failed: %s\n", e.what());
    return ExitStatus(1);
  }
  return ExitStatus(0);
}
