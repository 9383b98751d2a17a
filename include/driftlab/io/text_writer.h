// Buffered text file writer that fails loudly (std::runtime_error) when the disk does.
#pragma once

#include <cstdio>
#include <string>

namespace driftlab::io {

class TextWriter {
 public:
  explicit TextWriter(const std::string& path);
  ~TextWriter();
  TextWriter(const TextWriter&) = delete;
  TextWriter& operator=(const TextWriter&) = delete;
  void Line(const std::string& s);
  /// Write n characters of buf followed by a newline.
  void Raw(const char* buf, int n);
  /// printf-style line.
  void Printf(const char* fmt, ...) __attribute__((format(printf, 2, 3)));
  void Close();

 private:
  std::string path_;
  std::FILE* f_ = nullptr;
};

}  // namespace driftlab::io
