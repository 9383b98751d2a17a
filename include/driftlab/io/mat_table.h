// The rows of a MATLAB .mat log (v5, v7 and v7.3, through matio) as named columns, read with the
// same interface as CsvReader: the IMU and GNSS readers check them as they check a CSV file's
// rows. Problems are reported as "file: variable 'X' row N: what was wrong".
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "driftlab/io/mat_columns.h"

namespace driftlab::io {

class MatTable {
 public:
  /// Reads the named columns of `columns.variable`; throws InputError if the file is not a MAT
  /// file, the variable, a field or a label is missing, or a column is not a real numeric vector.
  MatTable(std::string path, const MatColumns& columns);

  const std::string& path() const { return path_; }
  /// The layout's column names, in the order given.
  const std::vector<std::string>& header() const { return header_; }
  bool HasColumn(std::string_view name) const { return Find(name) >= 0; }
  int Require(std::string_view name) const;
  int Find(std::string_view name) const;

  /// Advance to the next (kept) row; false at the end.
  bool Next();
  /// 1-based row number of the current row in the variable.
  long line() const { return static_cast<long>(row_) + 1; }
  double Number(int col) const;
  double NumberIn(int col, double lo, double hi, const char* unit) const;
  double Time(int col) const;
  /// MAT columns have no empty cells: the value itself (fallback when col < 0).
  double NumberOr(int col, double fallback) const;
  std::string Where() const;
  [[noreturn]] void Fail(const std::string& what) const;
  long rows_read() const { return rows_; }
  size_t EstimatedRows() const { return n_rows_; }

 private:
  std::string path_;
  std::string variable_;
  std::vector<std::string> header_;
  std::vector<std::vector<double>> data_;  ///< one vector per column of header_
  std::vector<double> change_;             ///< sample_on_change's column (empty: every row)
  size_t n_rows_ = 0;
  size_t row_ = 0;
  bool started_ = false;
  long rows_ = 0;
};

}  // namespace driftlab::io
