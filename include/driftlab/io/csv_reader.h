// A validating CSV reader: a header line of column names (an optional leading "# " is
// ignored), comma-separated numeric rows. Every problem is reported as
// "file:line: what was wrong (what was expected)" for the first bad row.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace driftlab::io {

class CsvReader {
 public:
  /// Reads the whole file; throws InputError if it cannot be opened, is empty or has no header.
  explicit CsvReader(std::string path);

  const std::string& path() const { return path_; }
  const std::vector<std::string>& header() const { return header_; }
  bool HasColumn(std::string_view name) const { return Find(name) >= 0; }
  /// Index of a column; throws InputError naming the missing column and the header found.
  int Require(std::string_view name) const;
  int Find(std::string_view name) const;

  /// Advance to the next data row; false at the end. Blank lines are errors except at the end.
  bool Next();
  /// Line number (1-based) of the current row.
  long line() const { return line_; }
  /// Field `col` of the current row as a finite number; throws InputError otherwise.
  double Number(int col) const;
  /// Number in [lo, hi] (unit for the message); throws InputError otherwise.
  double NumberIn(int col, double lo, double hi, const char* unit) const;
  /// A time stamp in seconds: |t| <= kMaxAbsTimeS, so that it fits int64 nanoseconds
  /// (Unix times of this century included).
  double Time(int col) const;
  static constexpr double kMaxAbsTimeS = 4e9;
  /// Like Number, but an empty field gives `fallback`.
  double NumberOr(int col, double fallback) const;
  /// "file:line" of the current row.
  std::string Where() const;
  /// Throw an InputError at the current row.
  [[noreturn]] void Fail(const std::string& what) const;
  long rows_read() const { return rows_; }

 private:
  std::string path_;
  std::string text_;
  size_t pos_ = 0;
  long line_ = 0;
  long rows_ = 0;
  std::vector<std::string> header_;
  std::vector<std::string_view> fields_;
};

}  // namespace driftlab::io
