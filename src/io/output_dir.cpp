#include "driftlab/io/output_dir.h"

#include <unistd.h>

#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace driftlab::io {
namespace fs = std::filesystem;

OutputDir::OutputDir(std::string final_path) : final_(std::move(final_path)) {
  while (final_.size() > 1 && final_.back() == '/') final_.pop_back();
  const fs::path parent = fs::absolute(final_).parent_path();
  std::error_code ec;
  fs::create_directories(parent, ec);
  temp_ = final_ + ".tmp-" + std::to_string(::getpid());
  fs::remove_all(temp_, ec);
  if (!fs::create_directory(temp_, ec) || ec)
    throw std::runtime_error("cannot create output folder " + temp_ + ": " + ec.message());
}

OutputDir::~OutputDir() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(temp_, ec);
}

std::string OutputDir::File(const std::string& name) const { return temp_ + "/" + name; }

void OutputDir::Commit() {
  std::error_code ec;
  const std::string old = final_ + ".old-" + std::to_string(::getpid());
  const bool had_old = fs::exists(final_);
  if (had_old) {
    fs::rename(final_, old, ec);
    if (ec) throw std::runtime_error("cannot replace " + final_ + ": " + ec.message());
  }
  fs::rename(temp_, final_, ec);
  if (ec) {
    if (had_old) fs::rename(old, final_);
    throw std::runtime_error("cannot move results into " + final_ + ": " + ec.message());
  }
  if (had_old) fs::remove_all(old, ec);
  committed_ = true;
}

}  // namespace driftlab::io
