#include "driftlab/io/csv_reader.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "driftlab/core/input_error.h"
#include "driftlab/io/input_file.h"

namespace driftlab::io {
namespace {

std::string_view Trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

void Split(std::string_view line, std::vector<std::string_view>* out) {
  out->clear();
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    if (comma == std::string_view::npos) {
      out->push_back(Trim(line.substr(start)));
      return;
    }
    out->push_back(Trim(line.substr(start, comma - start)));
    start = comma + 1;
  }
}

}  // namespace

CsvReader::CsvReader(std::string path) : path_(std::move(path)) {
  RequireRegularFile(path_);
  std::ifstream in(path_, std::ios::binary);
  if (!in) throw InputError(path_, "cannot open file (does it exist?)");
  std::ostringstream ss;
  ss << in.rdbuf();
  text_ = ss.str();
  // A UTF-8 byte-order mark (spreadsheet exports) is not part of the first column's name.
  if (text_.compare(0, 3, "\xEF\xBB\xBF") == 0) pos_ = 3;
  if (text_.find('\0') != std::string::npos)
    throw InputError(path_, "binary data (NUL byte) in a file expected to be CSV text");
  // Header: the first non-empty line.
  while (pos_ < text_.size()) {
    const size_t eol = text_.find('\n', pos_);
    std::string_view line(text_.data() + pos_,
                          (eol == std::string::npos ? text_.size() : eol) - pos_);
    pos_ = eol == std::string::npos ? text_.size() : eol + 1;
    ++line_;
    line = Trim(line);
    if (line.empty()) continue;
    if (line.substr(0, 1) == "#") line = Trim(line.substr(1));
    std::vector<std::string_view> names;
    Split(line, &names);
    for (auto n : names) {
      if (n.empty()) throw InputError(Where(), "empty column name in the header");
      header_.emplace_back(n);
    }
    return;
  }
  throw InputError(path_, "empty file: expected a header line of column names");
}

int CsvReader::Find(std::string_view name) const {
  for (size_t i = 0; i < header_.size(); ++i)
    if (header_[i] == name) return static_cast<int>(i);
  return -1;
}

int CsvReader::Require(std::string_view name) const {
  const int i = Find(name);
  if (i < 0) {
    std::string have;
    for (const auto& h : header_) have += (have.empty() ? "" : ",") + h;
    throw InputError(path_ + ":1", "missing column '" + std::string(name) +
                                       "' (header is: " + QuoteForMessage(have) + ")");
  }
  return i;
}

bool CsvReader::Next() {
  while (pos_ < text_.size()) {
    const size_t eol = text_.find('\n', pos_);
    const bool terminated = eol != std::string::npos;
    std::string_view line(text_.data() + pos_, (terminated ? eol : text_.size()) - pos_);
    pos_ = terminated ? eol + 1 : text_.size();
    ++line_;
    line = Trim(line);
    if (line.empty()) {
      // Only trailing blank lines are allowed.
      size_t p = pos_;
      while (p < text_.size() && (text_[p] == '\n' || text_[p] == '\r' || text_[p] == ' ')) ++p;
      if (p >= text_.size()) return false;
      Fail("blank line inside the data (expected " + std::to_string(header_.size()) +
           " comma-separated fields)");
    }
    Split(line, &fields_);
    if (fields_.size() != header_.size()) {
      Fail("expected " + std::to_string(header_.size()) + " fields as in the header, found " +
           std::to_string(fields_.size()) + (terminated ? "" : " (truncated last line?)"));
    }
    ++rows_;
    return true;
  }
  return false;
}

std::string CsvReader::Where() const { return path_ + ":" + std::to_string(line_); }

void CsvReader::Fail(const std::string& what) const { throw InputError(Where(), what); }

double CsvReader::Number(int col) const {
  const std::string_view f = fields_[col];
  double v = 0.0;
  const char* end = f.data() + f.size();
  auto [ptr, ec] = std::from_chars(f.data(), end, v);
  if (f.empty() || ec != std::errc() || ptr != end) {
    Fail("column '" + header_[col] + "': expected a number, got " + QuoteForMessage(f));
  }
  if (!std::isfinite(v)) {
    Fail("column '" + header_[col] + "': expected a finite number, got " + QuoteForMessage(f));
  }
  return v;
}

double CsvReader::NumberIn(int col, double lo, double hi, const char* unit) const {
  const double v = Number(col);
  if (!(v >= lo && v <= hi)) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "': %.6g %s is outside the accepted range [%.6g, %.6g] %s", v,
                  unit, lo, hi, unit);
    Fail("column '" + header_[col] + buf);
  }
  return v;
}

double CsvReader::Time(int col) const { return NumberIn(col, -kMaxAbsTimeS, kMaxAbsTimeS, "s"); }

double CsvReader::NumberOr(int col, double fallback) const {
  if (col < 0 || fields_[col].empty()) return fallback;
  return Number(col);
}

}  // namespace driftlab::io
