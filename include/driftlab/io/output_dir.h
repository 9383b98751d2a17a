// Result folders: outputs are written into a temporary sibling folder and renamed into place only
// when the job completed, so a failed run leaves nothing half-written (docs/design.md section 8),
// and nothing that is not a previous driftlab result of the same kind is ever replaced or deleted.
//
// Every result folder holds a marker file, `.driftlab-result`, whose first line is
// "driftlab result: <kind>" (compare, estimate, refine, batch, simulate, ins, ...). `--out DIR`
// is accepted when DIR does not exist, is an empty folder, or is a result folder of the same
// kind; anything else (a folder of the user's, a file, a device, a FIFO, a symbolic link, a
// result of another kind, a folder holding one of the run's inputs) is refused with InputError
// before any work starts.
//
// Temporary folders are named `DIR.tmp-<host>-<pid>` and hold the marker from the start; a run
// removes the stale ones of processes of its own host that no longer exist, and the
// SIGINT/SIGTERM/SIGHUP handler (InstallSignalCleanup) removes the live ones before exit.
#pragma once

#include <string>
#include <vector>

namespace driftlab::io {

/// Name of the marker file inside every result folder.
inline constexpr const char* kResultMarker = ".driftlab-result";

/// True when `path` is a folder holding the marker of a driftlab result of `kind`.
bool IsResultFolder(const std::string& path, const std::string& kind);

/// Throws InputError unless `final_path` may receive a result of `kind`: it does not exist, or
/// is an empty folder, or a result folder of that kind; and no path of `inputs` lies inside it.
/// `what` names the option in messages (e.g. "--out").
void CheckOutputTarget(const std::string& final_path, const std::string& kind,
                       const std::vector<std::string>& inputs, const std::string& what = "--out");

/// Creates `final_path` as an (empty) result folder of `kind` if it does not exist, or checks
/// that it is one (CheckOutputTarget's rules, in place): for folders that several processes fill
/// with sub-results (`batch --shard`). Never removes anything.
void OpenResultFolder(const std::string& final_path, const std::string& kind,
                      const std::vector<std::string>& inputs, const std::string& what = "--out");

/// Remove `<final_path>.tmp-<host>-<pid>` and `.old-` folders left by dead processes of this
/// host (only those that hold the marker or are empty). Called by OutputDir; exposed for tests.
int RemoveStaleTempFolders(const std::string& final_path);

class OutputDir {
 public:
  /// Checks the target (CheckOutputTarget), removes stale temporary folders, and creates the
  /// temporary folder with its marker; the parent of `final_path` is created if missing.
  OutputDir(std::string final_path, std::string kind, const std::vector<std::string>& inputs = {});
  ~OutputDir();
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  /// Path of a file inside the temporary folder.
  std::string File(const std::string& name) const;
  const std::string& temp_path() const { return temp_; }
  const std::string& final_path() const { return final_; }
  /// Atomically move the folder into place. A previous result of the same kind at the final path
  /// is moved aside first and removed only after the new one is in place.
  void Commit();

 private:
  std::string final_;
  std::string kind_;
  std::string temp_;
  bool committed_ = false;
};

/// Block SIGINT, SIGTERM and SIGHUP in the calling thread (and every thread it starts later) and
/// start a thread that waits for them: on one it removes every live temporary folder of the
/// process, then exits with 128 + the signal number. Call once, first thing in main().
void InstallSignalCleanup();

/// Has a signal arrived (the signal thread is removing the unfinished results)?
bool Interrupted();

/// The exit status main() should return: `rc`, or, once a signal is being handled, never (the
/// thread blocks while the signal thread removes the unfinished results and exits 128 + signal).
/// A failure the removal itself caused (a file vanishing under a writer) thus never shows as
/// exit 1.
int ExitStatus(int rc);

}  // namespace driftlab::io
