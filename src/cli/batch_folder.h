// The batch folder shared by `batch` (all flights, or one shard of them) and `merge`.
//
// DIR (a "batch" result folder) holds one "compare" result folder per flight, DIR/<name>/, each
// committed on its own when that flight is complete (io::OutputDir), so a failure or a killed
// task costs only the flights that were running. Besides the compare files, every flight folder
// holds rows.csv (that flight's rows of results.csv) and batch_flight.json (which flight file,
// with which methods, produced it), so `merge` rebuilds DIR/results.csv without recomputing
// anything and byte for byte as the single-machine `batch` writes it.
#pragma once

#include <string>
#include <vector>

#include "compare_outputs.h"

namespace driftlab::cli {

/// Files of a flight folder that only batch writes.
inline constexpr const char* kFlightRowsFile = "rows.csv";
inline constexpr const char* kFlightRecordFile = "batch_flight.json";

struct ManifestFlight {
  std::string entry;                 ///< as written in the manifest
  std::string path;                  ///< resolved against the manifest's folder, lexically normal
  std::string name;                  ///< the flight's `name:` (else its file stem): its folder
  std::vector<std::string> methods;  ///< the manifest's methods, else the flight's compare.methods
  std::string config_hash;           ///< FNV-1a of the flight file's bytes (hex)
};

struct Manifest {
  std::string path;
  std::vector<std::string> methods;  ///< as the manifest gives them (empty: each flight's own)
  std::vector<ManifestFlight> flights;
};

/// Read the manifest and the `name:` and `compare.methods` of every flight file (YAML only, no
/// data). Throws InputError (exit 2) with file:line: key for an unknown or repeated method, a
/// missing or repeated flight file, and a flight name that is not a single folder name or that
/// collides with another flight's.
Manifest LoadManifest(const std::string& path);

/// Why `name` cannot be a flight's folder below the batch folder ("" when it can): it must be
/// one path component (not empty, not "." or "..", no '/' or '\\', no control characters), not
/// hidden, not containing ".tmp-" or ".old-" (the names of unfinished folders) and not
/// "results.csv".
std::string BadFlightNameReason(const std::string& name);

/// --shard K/N: flight i (0-based, manifest order) belongs to shard i mod N.
struct Shard {
  int k = 0, n = 1;
  bool Has(size_t i) const { return static_cast<int>(i % static_cast<size_t>(n)) == k; }
};
/// Parses "K/N" (0 <= K < N <= 1000000); throws InputError("--shard", ...) otherwise.
Shard ParseShard(const std::string& text);

/// How a manifest flight stands in a batch folder.
enum class FlightState {
  kMissing,   ///< no folder (maybe an unfinished `<name>.tmp-*` one)
  kComplete,  ///< a complete folder of this flight file with these methods
  kStale,     ///< a complete folder, but of another flight file content or other methods
  kForeign,   ///< DIR/<name> exists but is not a complete batch flight folder
};

struct FlightStatus {
  FlightState state = FlightState::kMissing;
  std::string detail;  ///< for messages: why stale/foreign, or the unfinished temp folders
};

/// The state of one manifest flight in `dir`.
FlightStatus InspectFlightFolder(const std::string& dir, const ManifestFlight& f);

/// Complete flight folders of `dir` that are not flights of the manifest, as messages:
/// "name (not in the manifest)" or "name (flight file F again: its folder is 'other')".
struct Strays {
  std::vector<std::string> extra, duplicated;
  bool empty() const { return extra.empty() && duplicated.empty(); }
};
Strays FindStrays(const std::string& dir, const Manifest& m);

/// Write rows.csv and batch_flight.json of a flight into its (temporary) folder.
void WriteFlightRecord(const std::string& folder, const ManifestFlight& f,
                       const std::vector<ResultRow>& rows);

/// Write `dir`/results.csv (atomically) from the flight folders, in manifest order. Throws
/// InputError naming every missing, unfinished, stale, foreign, extra and duplicated flight when
/// `dir` does not hold each flight of the manifest exactly once. Returns the number of rows.
size_t MergeResults(const std::string& dir, const Manifest& m);

/// RFC 4180: the field as is, or in double quotes (inner quotes doubled) when it holds a comma,
/// a double quote, CR or LF.
std::string CsvField(const std::string& s);
/// Splits one CSV line into its fields (RFC 4180 quoting).
std::vector<std::string> SplitCsvLine(const std::string& line);

}  // namespace driftlab::cli
