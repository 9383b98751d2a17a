#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "commands.h"
#include "compare_outputs.h"
#include "driftlab/core/input_error.h"
#include "driftlab/harness/compare.h"
#include "driftlab/io/flight_loader.h"
#include "driftlab/io/output_dir.h"
#include "estimator_factory.h"

namespace driftlab::cli {

void AddCompareCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "compare", "Run every method on one flight, apply each estimate, and report before/after");
  struct Args {
    std::string flight, out;
    std::vector<std::string> methods;
    bool no_figures = false;
    bool strict = false;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("FLIGHT", args->flight, "flight YAML")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", args->out, "output folder")->required();
  cmd->add_option("--methods", args->methods,
                  "comma-separated methods (default: the flight's compare.methods, else "
                  "kalman,compensation,smoother)")
      ->delimiter(',');
  cmd->add_flag("--no-figures", args->no_figures, "skip the PNG figures and report.html");
  cmd->add_flag("--strict", args->strict,
                "exit 3 when any method's verdict is not ok (the results are written anyway)");
  cmd->callback([args]() {
    if (!args->methods.empty()) CheckMethodList(args->methods, "--methods");
    io::FlightSetup setup = io::LoadFlightSetup(args->flight);
    const Flight& flight = setup.flight;
    if (!args->methods.empty()) setup.compare.methods = args->methods;
    io::OutputDir dir(args->out, "compare", flight.input_files);
    const CompareOutputs out = RunAndWriteComparison(setup, dir.temp_path(), !args->no_figures,
                                                     /*progress=*/true);
    dir.Commit();
    std::printf("%s", out.table.c_str());
    if (!out.figures_note.empty()) std::printf("figures skipped: %s\n", out.figures_note.c_str());
    std::printf(
        "results in %s/ (summary.json, report.html, drift_<method>.csv, "
        "velocity_error.csv, *.png, config.yaml)\n",
        args->out.c_str());
    if (args->strict && out.not_ok > 0) {
      std::string names;
      for (const std::string& m : out.not_ok_methods) names += (names.empty() ? "" : ", ") + m;
      std::fprintf(stderr, "driftlab: --strict: %d method(s) not ok: %s (exit 3)\n", out.not_ok,
                   names.c_str());
      throw StrictFailure();
    }
  });
}

}  // namespace driftlab::cli
