#include "driftlab/io/text_writer.h"

#include <cstdarg>
#include <stdexcept>

namespace driftlab::io {

TextWriter::TextWriter(const std::string& path) : path_(path) {
  f_ = std::fopen(path.c_str(), "w");
  if (!f_) throw std::runtime_error("cannot write " + path);
}

TextWriter::~TextWriter() {
  if (f_) std::fclose(f_);
}

void TextWriter::Line(const std::string& s) { Raw(s.data(), static_cast<int>(s.size())); }

void TextWriter::Raw(const char* buf, int n) {
  if (std::fwrite(buf, 1, n, f_) != static_cast<size_t>(n) || std::fputc('\n', f_) == EOF)
    throw std::runtime_error("write failed: " + path_);
}

void TextWriter::Printf(const char* fmt, ...) {
  char buf[1024];
  va_list ap;
  va_start(ap, fmt);
  const int n = std::vsnprintf(buf, sizeof buf, fmt, ap);
  va_end(ap);
  Raw(buf, n < static_cast<int>(sizeof buf) ? n : static_cast<int>(sizeof buf) - 1);
}

void TextWriter::Close() {
  if (!f_) return;
  const bool ok = std::fflush(f_) == 0;
  std::fclose(f_);
  f_ = nullptr;
  if (!ok) throw std::runtime_error("write failed: " + path_);
}

}  // namespace driftlab::io
