// Outputs are written into a temporary sibling folder and renamed into place only when the job
// completed: a failed run leaves nothing half-written (DESIGN section 8).
#pragma once

#include <string>

namespace driftlab::io {

class OutputDir {
 public:
  /// Creates `<final>.tmp-<pid>`; the parent of `final` must exist or is created.
  explicit OutputDir(std::string final_path);
  ~OutputDir();
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  /// Path of a file inside the temporary folder.
  std::string File(const std::string& name) const;
  const std::string& temp_path() const { return temp_; }
  const std::string& final_path() const { return final_; }
  /// Atomically move the folder into place (an existing folder of that name is replaced).
  void Commit();

 private:
  std::string final_;
  std::string temp_;
  bool committed_ = false;
};

}  // namespace driftlab::io
