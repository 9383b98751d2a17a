// A validating CSV reader: a header line of column names (an optional leading "# " is
// ignored), comma-separated numeric rows. Every problem is reported as
// "file:line: what was wrong (what was expected)" for the first bad row.
//
// One pass over the file through a fixed buffer (1 MiB, grown only for a longer line): the
// memory it needs does not grow with the file, no row allocates, and the text is not copied
// into a stream first. Numbers are parsed with std::from_chars.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace driftlab::io {

class CsvReader {
 public:
  /// Opens the file and reads its header; throws InputError if it cannot be opened, is empty
  /// or has no header.
  explicit CsvReader(std::string path);
  ~CsvReader();
  CsvReader(const CsvReader&) = delete;
  CsvReader& operator=(const CsvReader&) = delete;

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
  /// Data rows expected from the file's size and the lines of its first megabyte: what to
  /// reserve for the rows, so that a long log is not copied as its vector grows.
  size_t EstimatedRows() const { return estimated_rows_; }
  /// Bytes of the file read so far (all of it once Next() returned false).
  std::uint64_t bytes_read() const { return bytes_; }

 private:
  /// The next line without its '\n' (valid until the following call); false at the end of the
  /// file. `terminated` says whether a '\n' ended it.
  bool NextLine(std::string_view* line, bool* terminated);
  /// Read more of the file after the unread part [begin_, end_); false at the end of the file.
  bool Fill();

  std::string path_;
  int fd_ = -1;
  std::unique_ptr<char[]> buf_;
  size_t capacity_ = 0;
  size_t begin_ = 0, end_ = 0;  ///< the unread part of buf_
  bool eof_ = false;
  std::uint64_t bytes_ = 0;
  size_t estimated_rows_ = 0;
  long line_ = 0;
  long rows_ = 0;
  std::vector<std::string> header_;
  /// The current row's fields, parsed as numbers on the way (the text for the others).
  struct Field {
    std::string_view text;
    double value = 0.0;
    bool parsed = false;
  };
  void Split(std::string_view line);
  std::vector<Field> fields_;
};

}  // namespace driftlab::io
