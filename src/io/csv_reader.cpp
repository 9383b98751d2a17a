#include "driftlab/io/csv_reader.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>

#if __has_include(<fast_float/fast_float.h>)
#include <fast_float/fast_float.h>  // Debian libfast-float-dev: about 1.3x std::from_chars
#define DRIFTLAB_FAST_FLOAT 1
#endif

#include "driftlab/core/input_error.h"
#include "driftlab/io/input_file.h"

namespace driftlab::io {
namespace {

constexpr size_t kChunkBytes = size_t{1} << 20;

std::string_view Trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

/// Parses [p, end) as a number (no leading blanks); returns where the number ends.
std::from_chars_result ParseDouble(const char* p, const char* end, double* v) {
#ifdef DRIFTLAB_FAST_FLOAT
  const auto r = fast_float::from_chars(p, end, *v);
  return {r.ptr, r.ec};
#else
  return std::from_chars(p, end, *v);
#endif
}

/// The header's names between commas, each trimmed.
void SplitNames(std::string_view line, std::vector<std::string_view>* out) {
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

/// Only spaces and carriage returns: what may follow a blank line at the end of the file.
bool OnlySpaces(std::string_view s) {
  for (char c : s)
    if (c != ' ' && c != '\r') return false;
  return true;
}

}  // namespace

CsvReader::CsvReader(std::string path) : path_(std::move(path)) {
  RequireRegularFile(path_);
  fd_ = ::open(path_.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd_ < 0) throw InputError(path_, "cannot open file (does it exist?)");
  capacity_ = kChunkBytes;
  buf_.reset(new char[capacity_]);
  Fill();
  struct stat st {};
  if (::fstat(fd_, &st) == 0 && end_ > 0) {
    size_t lines = 0;
    for (const char* p = buf_.get();
         (p = static_cast<const char*>(std::memchr(p, '\n', buf_.get() + end_ - p))) != nullptr;
         ++p)
      ++lines;
    const double bytes_per_line = static_cast<double>(end_) / static_cast<double>(lines + 1);
    estimated_rows_ = static_cast<size_t>(static_cast<double>(st.st_size) / bytes_per_line) + 1;
  }
  // A UTF-8 byte-order mark (spreadsheet exports) is not part of the first column's name.
  if (end_ >= 3 && std::memcmp(buf_.get(), "\xEF\xBB\xBF", 3) == 0) begin_ = 3;
  // Header: the first non-empty line.
  std::string_view line;
  bool terminated = false;
  while (NextLine(&line, &terminated)) {
    ++line_;
    line = Trim(line);
    if (line.empty()) continue;
    if (line.substr(0, 1) == "#") line = Trim(line.substr(1));
    std::vector<std::string_view> names;
    SplitNames(line, &names);
    for (auto n : names) {
      if (n.empty()) throw InputError(Where(), "empty column name in the header");
      header_.emplace_back(n);
    }
    fields_.reserve(header_.size() + 1);
    return;
  }
  throw InputError(path_, "empty file: expected a header line of column names");
}

CsvReader::~CsvReader() {
  if (fd_ >= 0) ::close(fd_);
}

bool CsvReader::Fill() {
  if (eof_) return false;
  if (begin_ > 0) {
    std::memmove(buf_.get(), buf_.get() + begin_, end_ - begin_);
    end_ -= begin_;
    begin_ = 0;
  }
  if (end_ == capacity_) {  // a line longer than the buffer
    std::unique_ptr<char[]> bigger(new char[2 * capacity_]);
    std::memcpy(bigger.get(), buf_.get(), end_);
    buf_ = std::move(bigger);
    capacity_ *= 2;
  }
  ssize_t n;
  do {
    n = ::read(fd_, buf_.get() + end_, capacity_ - end_);
  } while (n < 0 && errno == EINTR);
  if (n < 0) throw InputError(path_, std::string("read error (") + std::strerror(errno) + ")");
  if (n == 0) {
    eof_ = true;
    return false;
  }
  if (std::memchr(buf_.get() + end_, '\0', static_cast<size_t>(n)) != nullptr)
    throw InputError(path_, "binary data (NUL byte) in a file expected to be CSV text");
  end_ += static_cast<size_t>(n);
  bytes_ += static_cast<std::uint64_t>(n);
  return true;
}

bool CsvReader::NextLine(std::string_view* line, bool* terminated) {
  size_t scanned = 0;  // bytes after begin_ known to hold no '\n'
  while (true) {
    const char* start = buf_.get() + begin_;
    const char* nl =
        static_cast<const char*>(std::memchr(start + scanned, '\n', end_ - begin_ - scanned));
    if (nl != nullptr) {
      *line = std::string_view(start, nl - start);
      *terminated = true;
      begin_ += static_cast<size_t>(nl - start) + 1;
      return true;
    }
    scanned = end_ - begin_;
    if (!Fill()) {
      if (begin_ == end_) return false;
      *line = std::string_view(buf_.get() + begin_, end_ - begin_);
      *terminated = false;
      begin_ = end_;
      return true;
    }
  }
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
  std::string_view line;
  bool terminated = false;
  while (NextLine(&line, &terminated)) {
    ++line_;
    line = Trim(line);
    if (line.empty()) {
      // Only trailing blank lines (spaces and carriage returns) are allowed.
      const long blank_line = line_;
      while (NextLine(&line, &terminated)) {
        if (OnlySpaces(line)) continue;
        line_ = blank_line;
        Fail("blank line inside the data (expected " + std::to_string(header_.size()) +
             " comma-separated fields)");
      }
      return false;
    }
    Split(line);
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

void CsvReader::Split(std::string_view line) {
  // One pass: each field is parsed as a number where it starts, and where the number ends is
  // where the field ends if a comma (or the end of the line) follows. Anything else (blanks,
  // text, an empty field) is split off at the next comma and parsed, or reported, when asked.
  fields_.clear();
  const char* p = line.data();
  const char* const end = p + line.size();
  while (true) {
    Field f;
    const auto [ptr, ec] = ParseDouble(p, end, &f.value);
    if (ec == std::errc() && (ptr == end || *ptr == ',')) {
      f.text = std::string_view(p, static_cast<size_t>(ptr - p));
      f.parsed = true;
      p = ptr;
    } else {
      const char* q = static_cast<const char*>(std::memchr(p, ',', static_cast<size_t>(end - p)));
      if (q == nullptr) q = end;
      f.text = Trim(std::string_view(p, static_cast<size_t>(q - p)));
      p = q;
    }
    fields_.push_back(f);
    if (p == end) return;
    ++p;  // the comma
  }
}

double CsvReader::Number(int col) const {
  const Field& field = fields_[col];
  if (field.parsed && std::isfinite(field.value)) return field.value;
  const std::string_view f = field.text;
  double v = 0.0;
  const char* end = f.data() + f.size();
  auto [ptr, ec] = ParseDouble(f.data(), end, &v);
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
  if (col < 0 || fields_[col].text.empty()) return fallback;
  return Number(col);
}

}  // namespace driftlab::io
