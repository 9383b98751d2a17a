#include "driftlab/io/input_file.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>

#include "driftlab/core/input_error.h"

namespace driftlab::io {

std::string WhyNotRegularFile(const std::string& path) {
  if (path.empty()) return "expected a file name, got ''";
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    const int e = errno;
    if (e == ENOENT) return "file does not exist";
    if (e == ELOOP) return "a loop of symbolic links, expected a regular file";
    if (e == ENOTDIR) return "below something that is not a folder, expected a regular file";
    return std::string("not readable (") + std::strerror(e) + "), expected a regular file";
  }
  if (S_ISREG(st.st_mode)) return "";
  if (S_ISDIR(st.st_mode)) return "a folder, expected a regular file";
  if (S_ISFIFO(st.st_mode)) return "a FIFO (named pipe), expected a regular file";
  if (S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode)) return "a device, expected a regular file";
  if (S_ISSOCK(st.st_mode)) return "a socket, expected a regular file";
  return "not a regular file";
}

void RequireRegularFile(const std::string& path) {
  const std::string why = WhyNotRegularFile(path);
  if (!why.empty()) throw InputError(path, why == "file does not exist" ? why : "is " + why);
}

}  // namespace driftlab::io
