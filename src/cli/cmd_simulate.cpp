#include <cstdio>
#include <filesystem>
#include <string>

#include "commands.h"
#include "driftlab/io/output_dir.h"
#include "driftlab/io/scenario_loader.h"
#include "driftlab/io/simulation_files.h"
#include "driftlab/sim/simulator.h"

namespace driftlab::cli {

void AddSimulateCommand(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("simulate", "Generate a flight (IMU, GNSS, truth) from a scenario");
  struct Args {
    std::string scenario, out;
    long seed = -1;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("SCENARIO", args->scenario, "scenario YAML")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", args->out, "output folder")->required();
  cmd->add_option("--seed", args->seed, "random seed (default: the scenario's seed)")
      ->check(CLI::Range(0L, 9000000000000000000L));
  cmd->callback([args]() {
    const sim::Scenario sc = io::LoadScenario(args->scenario);
    sim::SimulateOptions opt;
    opt.seed = args->seed >= 0 ? static_cast<std::uint64_t>(args->seed) : sc.seed;
    std::fprintf(stderr, "simulate: %s, %.0f s at %.0f Hz IMU, seed %lu\n", sc.name.c_str(),
                 sc.profile.DurationS(), sc.imu.rate_hz, static_cast<unsigned long>(opt.seed));
    io::OutputDir dir(args->out, "simulate", {args->scenario});
    const sim::SimOutput out = sim::Simulate(sc, opt);
    io::WriteSimulation(out, dir.temp_path());
    dir.Commit();
    std::printf("wrote %s/{imu.csv,gnss.csv,truth.csv,flight.yaml}: %zu IMU, %zu GNSS epochs\n",
                args->out.c_str(), out.imu.size(), out.gnss.size());
  });
}

}  // namespace driftlab::cli
