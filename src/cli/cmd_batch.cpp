// driftlab batch MANIFEST.yaml --out DIR --jobs N: many flights in parallel, one compare folder
// each and one row per flight and method in results.csv (the smoother's rows are the labels of
// a generated test set).
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "commands.h"
#include "compare_outputs.h"
#include "driftlab/core/input_error.h"
#include "driftlab/io/flight_loader.h"
#include "driftlab/io/output_dir.h"
#include "driftlab/io/strict_yaml.h"
#include "driftlab/io/text_writer.h"

namespace driftlab::cli {
namespace {

struct Manifest {
  std::vector<std::string> flights;  // resolved paths
  std::vector<std::string> methods;  // empty: each flight's own compare.methods
};

Manifest LoadManifest(const std::string& path) {
  const YAML::Node root = io::LoadYamlFile(path);
  auto errors = std::make_shared<io::YamlErrors>(path);
  io::YamlMap top(root, "", errors);
  Manifest m;
  std::vector<std::string> files;
  top.Require("flights", &files);
  top.Get("methods", &m.methods);
  top.CheckUnknown();
  if (files.empty() && top.Has("flights"))
    top.Error("flights", "expected at least one flight file");
  namespace fs = std::filesystem;
  for (const std::string& f : files) {
    fs::path p(f);
    if (!p.is_absolute()) p = fs::path(path).parent_path() / p;
    if (!fs::exists(p)) top.Error("flights", "file '" + p.string() + "' does not exist");
    m.flights.push_back(p.lexically_normal().string());
  }
  errors->ThrowIfAny();
  return m;
}

}  // namespace

void AddBatchCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("batch", "Compare many flights in parallel; one results.csv");
  struct Args {
    std::string manifest, out;
    int jobs = 1;
    bool no_figures = false;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("MANIFEST", args->manifest,
                  "manifest YAML: flights: [a.yaml, ...], methods: [...]")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", args->out, "output folder")->required();
  cmd->add_option("--jobs", args->jobs, "flights processed in parallel")->check(CLI::Range(1, 64));
  cmd->add_flag("--no-figures", args->no_figures, "skip the PNG figures and report.html");
  cmd->callback([args]() {
    const Manifest manifest = LoadManifest(args->manifest);
    // Load every flight first: bad input stops the batch before any work.
    std::vector<io::FlightSetup> setups;
    for (const std::string& f : manifest.flights) {
      setups.push_back(io::LoadFlightSetup(f));
      if (!manifest.methods.empty()) setups.back().compare.methods = manifest.methods;
    }
    for (size_t i = 0; i < setups.size(); ++i)
      for (size_t k = 0; k < i; ++k)
        if (setups[i].flight.name == setups[k].flight.name)
          throw InputError(args->manifest, "two flights are named '" + setups[i].flight.name +
                                               "': their folders would collide");

    std::vector<std::string> inputs = {args->manifest};
    for (const io::FlightSetup& s : setups)
      inputs.insert(inputs.end(), s.flight.input_files.begin(), s.flight.input_files.end());
    io::OutputDir dir(args->out, "batch", inputs);
    std::vector<CompareOutputs> outputs(setups.size());
    std::vector<std::string> failures(setups.size());
    std::atomic<size_t> next{0};
    std::atomic<int> done{0};
    std::mutex log_mutex;
    auto worker = [&]() {
      for (size_t i = next++; i < setups.size(); i = next++) {
        const Flight& f = setups[i].flight;
        try {
          const std::string sub = dir.File(f.name);
          std::filesystem::create_directory(sub);
          outputs[i] = RunAndWriteComparison(setups[i], sub, !args->no_figures, /*progress=*/false);
        } catch (const std::exception& e) {
          failures[i] = e.what();
        }
        std::lock_guard<std::mutex> lock(log_mutex);
        std::fprintf(stderr, "batch: [%d/%zu] %s %s\n", ++done, setups.size(), f.name.c_str(),
                     failures[i].empty() ? "done" : ("FAILED: " + failures[i]).c_str());
      }
    };
    std::vector<std::thread> pool;
    const int n = std::min<int>(args->jobs, static_cast<int>(setups.size()));
    for (int t = 0; t < n; ++t) pool.emplace_back(worker);
    for (auto& t : pool) t.join();

    std::string failed;
    for (size_t i = 0; i < setups.size(); ++i)
      if (!failures[i].empty()) failed += "\n  " + setups[i].flight.name + ": " + failures[i];
    if (!failed.empty())
      throw std::runtime_error("batch: flights failed, nothing written:" + failed);

    io::TextWriter w(dir.File("results.csv"));
    w.Line(ResultsCsvHeader());
    for (const CompareOutputs& o : outputs)
      for (const ResultRow& r : o.rows) w.Line(ResultsCsvRow(r));
    w.Close();
    dir.Commit();
    std::printf("batch: %zu flights, results in %s/results.csv (one folder per flight)\n",
                setups.size(), args->out.c_str());
  });
}

}  // namespace driftlab::cli
