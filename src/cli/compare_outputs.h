// Runs the comparison of one flight and writes its folder (shared by `compare` and `batch`).
#pragma once

#include <string>
#include <vector>

#include "driftlab/core/flight.h"
#include "driftlab/io/flight_loader.h"
#include "summary_json.h"

namespace driftlab::cli {

/// One row of batch's results.csv.
struct ResultRow {
  std::string flight, method;
  Vec3 drift_deg_per_h, sigma_deg_per_h, error_deg_per_h;  // NaN where absent
  double rms_e_before_mps, rms_n_before_mps, rms_e_after_mps, rms_n_after_mps;
  double transient_s, wall_s;
};

struct CompareOutputs {
  Json summary;
  std::string table;         ///< the one-screen table
  std::string figures_note;  ///< why figures were skipped ("" if drawn or not asked for)
  std::vector<ResultRow> rows;
  int not_ok = 0;                           ///< methods with a verdict other than ok
  std::vector<std::string> not_ok_methods;  ///< their names
};

/// Run every method of setup.compare.methods and write summary.json, drift_<method>.csv,
/// velocity_error.csv, config.yaml and (if figures) the PNGs and report.html into dir.
/// progress: step lines on stderr.
CompareOutputs RunAndWriteComparison(const io::FlightSetup& setup, const std::string& dir,
                                     bool figures, bool progress);

/// The header and rows of results.csv.
std::string ResultsCsvHeader();
std::string ResultsCsvRow(const ResultRow& r);

}  // namespace driftlab::cli
