// driftlab batch MANIFEST.yaml --out DIR [--jobs N] [--shard K/N] [--resume]: many flights in
// parallel, one compare folder each, committed flight by flight (batch_folder.h), and without
// --shard one row per flight and method in DIR/results.csv (the smoother's rows are the labels
// of a generated test set). driftlab merge DIR --manifest MANIFEST.yaml: results.csv from the
// folders the shards wrote.
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "batch_folder.h"
#include "commands.h"
#include "compare_outputs.h"
#include "driftlab/core/input_error.h"
#include "driftlab/io/flight_loader.h"
#include "driftlab/io/output_dir.h"

namespace driftlab::cli {
namespace {

constexpr int kMaxJobs = 64;
/// Flights loaded by the up-front check are kept for their worker up to this many bytes of data
/// (about 40 flight-hours at 100 Hz); the others are loaded again by their worker, so a long
/// manifest needs memory for --jobs flights only.
constexpr size_t kKeepLoadedBytes = size_t{1} << 30;

size_t DataBytes(const io::FlightSetup& s) {
  const Flight& f = s.flight;
  return f.imu.size() * sizeof(ImuSample) + f.gnss.size() * sizeof(GnssSample) +
         f.truth.size() * sizeof(NavState);
}

io::FlightSetup LoadManifestFlight(const Manifest& m, const ManifestFlight& mf) {
  io::FlightSetup f = io::LoadFlightSetup(mf.path);
  if (!m.methods.empty()) f.compare.methods = m.methods;
  return f;
}

}  // namespace

void AddBatchCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("batch", "Compare many flights in parallel; one results.csv");
  struct Args {
    std::string manifest, out, shard;
    int jobs = 1;
    bool no_figures = false, resume = false;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("MANIFEST", args->manifest,
                  "manifest YAML: flights: [a.yaml, ...], methods: [...]")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", args->out, "output folder")->required();
  cmd->add_option("--jobs", args->jobs, "flights processed in parallel (1 to 64)");
  cmd->add_option("--shard", args->shard,
                  "K/N: only the flights i with i mod N == K (0-based manifest order); "
                  "`driftlab merge` writes results.csv once every shard is done");
  cmd->add_flag("--resume", args->resume,
                "skip the flights whose folder in --out is complete (same flight file and "
                "methods) and run the rest");
  cmd->add_flag("--no-figures", args->no_figures, "skip the PNG figures and report.html");
  cmd->callback([args]() {
    if (args->jobs < 1 || args->jobs > kMaxJobs)
      throw InputError("--jobs", "expected a whole number of flights in parallel from 1 to " +
                                     std::to_string(kMaxJobs) + ", got " +
                                     std::to_string(args->jobs));
    const bool sharded = !args->shard.empty();
    const Shard shard = sharded ? ParseShard(args->shard) : Shard{};
    const std::string tag =
        sharded ? "batch [shard " + std::to_string(shard.k) + "/" + std::to_string(shard.n) + "]"
                : "batch";
    const Manifest manifest = LoadManifest(args->manifest);
    while (args->out.size() > 1 && args->out.back() == '/') args->out.pop_back();
    const std::string& out = args->out;

    // Which flights of this shard still need a run.
    std::vector<size_t> todo;
    size_t selected = 0, skipped = 0;
    const bool have_dir = io::IsResultFolder(out, "batch");
    for (size_t i = 0; i < manifest.flights.size(); ++i) {
      if (!shard.Has(i)) continue;
      ++selected;
      if (args->resume && have_dir) {
        const FlightStatus st = InspectFlightFolder(out, manifest.flights[i]);
        if (st.state == FlightState::kComplete) {
          ++skipped;
          continue;
        }
        if (st.state == FlightState::kStale)
          std::fprintf(stderr, "%s: %s: redone, its folder is stale: %s\n", tag.c_str(),
                       manifest.flights[i].name.c_str(), st.detail.c_str());
      }
      todo.push_back(i);
    }

    // A folder of another manifest is refused before anything is loaded.
    if (have_dir) {
      const Strays strays = FindStrays(out, manifest);
      if (!strays.empty()) {
        std::string what;
        for (const auto& s : strays.duplicated) what += "\n  duplicated: " + s;
        for (const auto& s : strays.extra) what += "\n  extra: " + s;
        throw InputError("--out", "'" + out + "' holds flights that are not those of " +
                                      args->manifest +
                                      " (give a new folder, or remove them):" + what);
      }
    }
    // Bad input anywhere stops the batch before any work: load every flight to run (keeping the
    // first ones for their worker, up to kKeepLoadedBytes).
    std::vector<std::string> inputs = {args->manifest};
    for (const ManifestFlight& f : manifest.flights) inputs.push_back(f.path);
    std::vector<std::vector<std::string>> flight_inputs(manifest.flights.size());
    std::vector<std::unique_ptr<io::FlightSetup>> loaded(manifest.flights.size());
    size_t kept_bytes = 0;
    for (size_t i : todo) {
      auto f = std::make_unique<io::FlightSetup>(LoadManifestFlight(manifest, manifest.flights[i]));
      flight_inputs[i] = f->flight.input_files;
      inputs.insert(inputs.end(), f->flight.input_files.begin(), f->flight.input_files.end());
      if (kept_bytes + DataBytes(*f) <= kKeepLoadedBytes) {
        kept_bytes += DataBytes(*f);
        loaded[i] = std::move(f);
      }
    }
    io::CheckOutputTarget(out, "batch", inputs);
    for (size_t i : todo)
      io::CheckOutputTarget(out + "/" + manifest.flights[i].name, "compare", flight_inputs[i],
                            "--out");
    io::OpenResultFolder(out, "batch", inputs);
    // A results.csv from before no longer describes the folders once one of them is redone.
    std::error_code ec;
    if (!todo.empty() && std::filesystem::remove(out + "/results.csv", ec))
      std::fprintf(stderr, "%s: removed the previous %s/results.csv (%s rewrites it)\n",
                   tag.c_str(), out.c_str(), sharded ? "merge" : "this batch");
    std::fprintf(stderr,
                 "%s: %zu of %zu flights in this run: %zu already complete (skipped), %zu "
                 "to run\n",
                 tag.c_str(), selected, manifest.flights.size(), skipped, todo.size());

    std::vector<std::string> failures(manifest.flights.size());
    std::atomic<size_t> next{0};
    std::atomic<int> done{0};
    std::mutex log_mutex;
    auto worker = [&]() {
      for (size_t t = next++; t < todo.size(); t = next++) {
        const size_t i = todo[t];
        const ManifestFlight& mf = manifest.flights[i];
        const auto t0 = std::chrono::steady_clock::now();
        try {
          std::unique_ptr<io::FlightSetup> f = std::move(loaded[i]);
          if (!f) f = std::make_unique<io::FlightSetup>(LoadManifestFlight(manifest, mf));
          io::OutputDir dir(out + "/" + mf.name, "compare", f->flight.input_files);
          const CompareOutputs o =
              RunAndWriteComparison(*f, dir.temp_path(), !args->no_figures, /*progress=*/false);
          f.reset();  // its memory is free for the next flight
          WriteFlightRecord(dir.temp_path(), mf, o.rows);
          dir.Commit();
        } catch (const std::exception& e) {
          failures[i] = e.what();
          if (failures[i].empty()) failures[i] = "unknown error";
        }
        const double s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::lock_guard<std::mutex> lock(log_mutex);
        std::fprintf(stderr, "%s: [%d/%zu] %s %s (%.1f s)\n", tag.c_str(), ++done, todo.size(),
                     mf.name.c_str(),
                     failures[i].empty() ? "done" : ("FAILED: " + failures[i]).c_str(), s);
      }
    };
    std::vector<std::thread> pool;
    const int n = std::min<int>(args->jobs, static_cast<int>(todo.size()));
    for (int t = 0; t < n; ++t) pool.emplace_back(worker);
    for (auto& t : pool) t.join();

    std::string failed;
    int n_failed = 0;
    for (size_t i = 0; i < manifest.flights.size(); ++i)
      if (!failures[i].empty()) {
        failed += "\n  " + manifest.flights[i].name + ": " + failures[i];
        ++n_failed;
      }
    if (n_failed > 0) {
      throw std::runtime_error(
          tag + ": " + std::to_string(n_failed) + " of " + std::to_string(todo.size()) +
          " flights failed (their folders were not written; the " +
          std::to_string(todo.size() - n_failed) + " finished ones are in " + out +
          "; rerun with --resume to redo only the failed ones; no results.csv written):" + failed);
    }
    if (sharded) {
      std::printf(
          "%s: %zu flights run, %zu already complete, folders in %s/ (merge with "
          "`driftlab merge %s --manifest %s` once every shard is done)\n",
          tag.c_str(), todo.size(), skipped, out.c_str(), out.c_str(), args->manifest.c_str());
      return;
    }
    const size_t rows = MergeResults(out, manifest);
    std::printf(
        "batch: %zu flights (%zu run, %zu already complete), %zu rows in %s/results.csv "
        "(one folder per flight)\n",
        manifest.flights.size(), todo.size(), skipped, rows, out.c_str());
  });
}

void AddMergeCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "merge",
      "Write DIR/results.csv from the flight folders of batch shards (checks that each "
      "flight of the manifest is there exactly once)");
  struct Args {
    std::string dir, manifest;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("DIR", args->dir, "the batch folder (--out of every shard)")->required();
  cmd->add_option("--manifest", args->manifest, "the manifest the shards ran")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->callback([args]() {
    while (args->dir.size() > 1 && args->dir.back() == '/') args->dir.pop_back();
    const Manifest manifest = LoadManifest(args->manifest);
    if (!io::IsResultFolder(args->dir, "batch"))
      throw InputError(args->dir, "not a driftlab batch folder (it has no " +
                                      std::string(io::kResultMarker) + " of kind batch)");
    const size_t rows = MergeResults(args->dir, manifest);
    std::printf("merge: %zu flights, %zu rows in %s/results.csv\n", manifest.flights.size(), rows,
                args->dir.c_str());
  });
}

}  // namespace driftlab::cli
