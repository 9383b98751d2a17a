// Where the columns of a log are in a MATLAB .mat file (imu.format: mat, gnss.format: mat):
// the variable (a struct of column vectors, or a numeric matrix with one row per sample), and
// for each column name of one of the CSV layouts the struct field, the matrix column's label or
// its 1-based number. The rows are then read and checked exactly as that CSV layout's rows.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace driftlab::io {

struct MatColumns {
  /// The variable: a struct (1x1) whose fields are column vectors of one length, or a 2-D
  /// numeric matrix whose rows are the samples.
  std::string variable;
  /// For a matrix: a cell array of strings naming its columns (e.g. IMU_label). Optional: without
  /// it the columns are given by number.
  std::string labels;
  /// The CSV layout the rows stand for (an imu.format / gnss.format other than mat); its column
  /// names are the keys of `columns`. Empty: increments (IMU), canonical (GNSS).
  std::string layout;
  /// Layout column name -> struct field, label, or 1-based column number ("2").
  std::vector<std::pair<std::string, std::string>> columns;
  /// Layout column name -> factor applied to the MAT values (e.g. t_s: 0.001 for milliseconds).
  std::vector<std::pair<std::string, double>> scale;
  /// Optional field/label/column: a row is kept only where its value differs from the row
  /// before (logs that hold a GNSS fix on every frame until the next one); the first row is kept.
  std::string sample_on_change;
};

}  // namespace driftlab::io
