#include "driftlab/io/output_dir.h"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <stdexcept>
#include <system_error>
#include <thread>
#include <vector>

#include "driftlab/core/input_error.h"

namespace driftlab::io {
namespace fs = std::filesystem;

namespace {

const char kMarkerPrefix[] = "driftlab result: ";

std::string HostName() {
  char buf[256] = {0};
  if (::gethostname(buf, sizeof buf - 1) != 0 || buf[0] == '\0') return "localhost";
  std::string h(buf);
  for (char& c : h)
    if (c == '/' || c == ' ') c = '_';
  return h;
}

std::string StripTrailingSlashes(std::string p) {
  while (p.size() > 1 && p.back() == '/') p.pop_back();
  return p;
}

/// The kind written in a folder's marker, or "" when it has none.
std::string MarkerKind(const fs::path& dir) {
  std::error_code ec;
  const fs::path marker = dir / kResultMarker;
  if (!fs::is_regular_file(fs::symlink_status(marker, ec))) return "";
  std::ifstream in(marker);
  std::string line;
  if (!std::getline(in, line)) return "";
  const std::string prefix = kMarkerPrefix;
  if (line.compare(0, prefix.size(), prefix) != 0) return "";
  return line.substr(prefix.size());
}

void WriteMarker(const fs::path& dir, const std::string& kind) {
  std::ofstream out(dir / kResultMarker);
  out << kMarkerPrefix << kind << "\n"
      << "host: " << HostName() << "\npid: " << ::getpid() << "\n"
      << "This folder was written by driftlab; driftlab replaces it only with a newer result of "
         "the same kind.\n";
  if (!out) throw std::runtime_error("cannot write " + (dir / kResultMarker).string());
}

bool IsEmptyDir(const fs::path& p) {
  std::error_code ec;
  return fs::is_empty(p, ec) && !ec;
}

/// Empty, or holding nothing but the marker file whatever its content: a run killed between
/// creating its temporary folder and finishing the marker leaves this.
bool IsEmptyOrOnlyMarker(const fs::path& p) {
  std::error_code ec;
  int entries = 0;
  for (fs::directory_iterator it(p, ec), end; !ec && it != end; it.increment(ec)) {
    if (++entries > 1 || it->path().filename() != kResultMarker ||
        !fs::is_regular_file(fs::symlink_status(it->path(), ec)))
      return false;
  }
  return !ec;
}

/// Is `inner` equal to or below `outer` (both absolute and lexically normal)?
bool IsInside(const fs::path& inner, const fs::path& outer) {
  auto i = inner.begin();
  for (auto o = outer.begin(); o != outer.end(); ++o, ++i) {
    if (o->empty()) continue;  // a trailing separator
    if (i == inner.end() || *i != *o) return false;
  }
  return true;
}

fs::path Canonical(const std::string& p) {
  std::error_code ec;
  fs::path c = fs::weakly_canonical(fs::absolute(p, ec), ec);
  if (ec) c = fs::absolute(p, ec).lexically_normal();
  return c;
}

std::string Article(const std::string& word) {
  return (!word.empty() && std::string("aeiou").find(word[0]) != std::string::npos ? "an " : "a ") +
         word;
}

std::string FileTypeName(fs::file_type t) {
  switch (t) {
    case fs::file_type::regular:
      return "a file";
    case fs::file_type::symlink:
      return "a symbolic link";
    case fs::file_type::block:
    case fs::file_type::character:
      return "a device";
    case fs::file_type::fifo:
      return "a FIFO";
    case fs::file_type::socket:
      return "a socket";
    default:
      return "not a folder";
  }
}

// --- live temporary folders, for the signal thread ---
struct Pending {
  std::string temp, final;
};
std::mutex& RegistryMutex() {
  static std::mutex m;
  return m;
}
std::vector<Pending>& Registry() {
  static std::vector<Pending> r;
  return r;
}
/// Set, under the registry mutex, by the signal thread before it removes anything.
std::atomic<bool> g_interrupted{false};

/// Called by a thread that must not go on once a signal is being handled: the signal thread
/// removes the unfinished results and ends the process with 128 + the signal number.
[[noreturn]] void WaitForSignalExit() {
  for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));
}
void Register(const std::string& temp, const std::string& final) {
  std::lock_guard<std::mutex> lock(RegistryMutex());
  if (g_interrupted) WaitForSignalExit();
  Registry().push_back({temp, final});
}
void Unregister(const std::string& temp) {
  std::lock_guard<std::mutex> lock(RegistryMutex());
  auto& r = Registry();
  for (size_t i = 0; i < r.size(); ++i)
    if (r[i].temp == temp) {
      r.erase(r.begin() + static_cast<long>(i));
      return;
    }
}

/// Undo one pending result: remove its temporary folder. (A previous result is moved aside only
/// inside Commit, under the registry mutex, so the signal thread never sees it moved aside.)
void Abandon(const Pending& p) {
  std::error_code ec;
  // Other threads may still be writing into it: retry until it is gone.
  for (int attempt = 0; attempt < 20 && fs::exists(fs::symlink_status(p.temp, ec)); ++attempt) {
    fs::remove_all(p.temp, ec);
    if (ec) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

}  // namespace

bool IsResultFolder(const std::string& path, const std::string& kind) {
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(path, ec);
  return fs::is_directory(st) && MarkerKind(path) == kind;
}

void CheckOutputTarget(const std::string& final_path_in, const std::string& kind,
                       const std::vector<std::string>& inputs, const std::string& what) {
  if (final_path_in.empty()) throw InputError(what, "expected a folder path, got ''");
  const std::string final_path = StripTrailingSlashes(final_path_in);
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(final_path, ec);
  if (ec == std::errc::not_a_directory)
    throw InputError(what, "'" + final_path +
                               "': a part of this path is a file: cannot create a folder below it");
  if (ec && ec != std::errc::no_such_file_or_directory)
    throw InputError(what, "cannot inspect '" + final_path + "': " + ec.message());
  if (fs::exists(st)) {
    if (!fs::is_directory(st)) {
      throw InputError(what, "'" + final_path + "' is " + FileTypeName(st.type()) +
                                 ", not a folder driftlab wrote; nothing was changed (give a "
                                 "new folder name)");
    }
    const std::string found = MarkerKind(final_path);
    if (found != kind && !IsEmptyDir(final_path)) {
      if (!found.empty()) {
        throw InputError(what, "'" + final_path + "' holds a driftlab " + found + " result, not " +
                                   Article(kind) +
                                   " result; nothing was changed (give a new folder name)");
      }
      throw InputError(what, "'" + final_path + "' exists and is not " +
                                 Article("driftlab " + kind) + " result (it has no " +
                                 kResultMarker +
                                 " file): driftlab never replaces a folder it did not write; "
                                 "nothing was changed (give a new folder name)");
    }
  }
  const fs::path target = Canonical(final_path);
  for (const std::string& in : inputs) {
    if (in.empty()) continue;
    if (IsInside(Canonical(in), target)) {
      throw InputError(what, "'" + final_path + "' contains an input of this run ('" + in +
                                 "'); writing the results there would replace it (give a "
                                 "folder that holds no input)");
    }
  }
  // The parent must be a folder (or creatable): a path below a file is refused here, not later.
  const fs::path parent = fs::absolute(final_path, ec).parent_path();
  for (fs::path p = parent; !p.empty(); p = p.parent_path()) {
    const fs::file_status ps = fs::status(p, ec);
    if (fs::exists(ps)) {
      if (!fs::is_directory(ps))
        throw InputError(what, "'" + p.string() + "' is " + FileTypeName(ps.type()) +
                                   ": cannot create a folder below it");
      break;
    }
    if (p == p.parent_path()) break;
  }
}

void OpenResultFolder(const std::string& final_path_in, const std::string& kind,
                      const std::vector<std::string>& inputs, const std::string& what) {
  CheckOutputTarget(final_path_in, kind, inputs, what);
  const std::string final_path = StripTrailingSlashes(final_path_in);
  std::error_code ec;
  if (IsResultFolder(final_path, kind)) return;
  // Many processes (the tasks of a job array) may open the folder at the same moment: it appears
  // with its marker in one rename, so no process ever sees it without one.
  const fs::path parent = fs::absolute(final_path, ec).parent_path();
  fs::create_directories(parent, ec);
  if (ec) throw InputError(what, "cannot create '" + parent.string() + "': " + ec.message());
  RemoveStaleTempFolders(final_path);
  const std::string temp = final_path + ".tmp-" + HostName() + "-" + std::to_string(::getpid());
  {
    // Created, marked and renamed under the registry mutex, as OutputDir does: the signal thread
    // either finds the folder done (renamed or removed) or has stopped the run before it
    // exists. (Registered before and created after, a signal between the two let the signal
    // thread remove nothing and exit while this thread created the folder: it survived.)
    std::lock_guard<std::mutex> lock(RegistryMutex());
    if (g_interrupted) WaitForSignalExit();
    fs::remove_all(temp, ec);
    fs::create_directory(temp, ec);
    if (ec) throw InputError(what, "cannot create '" + temp + "': " + ec.message());
    try {
      WriteMarker(temp, kind);
    } catch (...) {
      fs::remove_all(temp, ec);
      throw;
    }
    fs::rename(temp, final_path, ec);  // replaces an empty folder; fails on a non-empty one
    if (ec) fs::remove_all(temp, ec);
  }
  if (!IsResultFolder(final_path, kind)) CheckOutputTarget(final_path, kind, inputs, what);
  if (!IsResultFolder(final_path, kind))
    throw InputError(what, "cannot create '" + final_path + "' as a driftlab " + kind + " folder");
}

int RemoveStaleTempFolders(const std::string& final_path_in) {
  const std::string final_path = StripTrailingSlashes(final_path_in);
  const fs::path abs = fs::absolute(final_path).lexically_normal();
  const fs::path parent = abs.parent_path();
  const std::string base = abs.filename().string();
  const std::string host = HostName();
  std::error_code ec;
  int removed = 0;
  std::vector<fs::path> entries;
  for (fs::directory_iterator it(parent, ec), end; !ec && it != end; it.increment(ec))
    entries.push_back(it->path());
  for (const fs::path& p : entries) {
    const std::string name = p.filename().string();
    bool is_old = false;
    std::string suffix;
    if (name.rfind(base + ".tmp-", 0) == 0) {
      suffix = name.substr(base.size() + 5);
    } else if (name.rfind(base + ".old-", 0) == 0) {
      suffix = name.substr(base.size() + 5);
      is_old = true;
    } else {
      continue;
    }
    const size_t dash = suffix.rfind('-');
    if (dash == std::string::npos || suffix.substr(0, dash) != host) continue;
    const std::string pid_s = suffix.substr(dash + 1);
    if (pid_s.empty() || pid_s.find_first_not_of("0123456789") != std::string::npos) continue;
    const long pid = std::strtol(pid_s.c_str(), nullptr, 10);
    if (pid <= 0 || pid == ::getpid()) continue;
    if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;  // still alive
    if (!fs::is_directory(fs::symlink_status(p, ec))) continue;
    if (MarkerKind(p).empty() && !IsEmptyOrOnlyMarker(p)) continue;  // not ours: leave it
    if (is_old && !fs::exists(fs::symlink_status(abs, ec))) {
      fs::rename(p, abs, ec);  // the new result never arrived: put the previous one back
    } else {
      fs::remove_all(p, ec);
    }
    if (!ec) ++removed;
  }
  return removed;
}

OutputDir::OutputDir(std::string final_path, std::string kind,
                     const std::vector<std::string>& inputs)
    : final_(StripTrailingSlashes(std::move(final_path))), kind_(std::move(kind)) {
  CheckOutputTarget(final_, kind_, inputs);
  std::error_code ec;
  const fs::path parent = fs::absolute(final_).parent_path();
  fs::create_directories(parent, ec);
  if (ec) throw InputError("--out", "cannot create '" + parent.string() + "': " + ec.message());
  RemoveStaleTempFolders(final_);
  temp_ = final_ + ".tmp-" + HostName() + "-" + std::to_string(::getpid());
  {
    // Registered and created under the registry mutex: the signal thread either removes this
    // folder or has already stopped the run before it exists.
    std::lock_guard<std::mutex> lock(RegistryMutex());
    if (g_interrupted) WaitForSignalExit();
    if (fs::exists(fs::symlink_status(temp_, ec)) && !MarkerKind(temp_).empty())
      fs::remove_all(temp_, ec);
    if (!fs::create_directory(temp_, ec) || ec)
      throw std::runtime_error("cannot create output folder " + temp_ + ": " +
                               (ec ? ec.message() : "it exists"));
    Registry().push_back({temp_, final_});
  }
  WriteMarker(temp_, kind_);
}

OutputDir::~OutputDir() {
  if (committed_) return;
  Abandon({temp_, final_});
  Unregister(temp_);
}

std::string OutputDir::File(const std::string& name) const { return temp_ + "/" + name; }

void OutputDir::Commit() {
  // Something may have appeared at the final path while the job ran: check again.
  CheckOutputTarget(final_, kind_, {});
  // The renames and the unregistration happen under the registry mutex, so the signal thread
  // sees either a pending result (and removes it) or a committed one (and leaves it).
  std::lock_guard<std::mutex> lock(RegistryMutex());
  if (g_interrupted) WaitForSignalExit();
  std::error_code ec;
  const std::string old = final_ + ".old-" + HostName() + "-" + std::to_string(::getpid());
  const bool had_old = fs::exists(fs::symlink_status(final_, ec));
  if (had_old) {
    fs::rename(final_, old, ec);
    if (ec) throw std::runtime_error("cannot replace " + final_ + ": " + ec.message());
  }
  fs::rename(temp_, final_, ec);
  if (ec) {
    if (had_old) fs::rename(old, final_);
    throw std::runtime_error("cannot move results into " + final_ + ": " + ec.message());
  }
  committed_ = true;
  auto& r = Registry();
  for (size_t i = 0; i < r.size(); ++i)
    if (r[i].temp == temp_) {
      r.erase(r.begin() + static_cast<long>(i));
      break;
    }
  if (had_old) fs::remove_all(old, ec);
}

bool Interrupted() { return g_interrupted.load(); }

int ExitStatus(int rc) {
  if (g_interrupted) WaitForSignalExit();
  return rc;
}

void InstallSignalCleanup() {
  static std::once_flag once;
  std::call_once(once, []() {
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGINT);
    sigaddset(&set, SIGTERM);
    sigaddset(&set, SIGHUP);
    pthread_sigmask(SIG_BLOCK, &set, nullptr);
    std::thread([set]() {
      int sig = 0;
      if (sigwait(&set, &sig) != 0) return;
      std::vector<Pending> pending;
      {
        std::lock_guard<std::mutex> lock(RegistryMutex());
        g_interrupted = true;
        pending = Registry();
      }
      for (const Pending& p : pending) Abandon(p);
      std::fprintf(stderr, "driftlab: interrupted by signal %d; %s\n", sig,
                   pending.empty() ? "nothing was written" : "the unfinished results were removed");
      std::_Exit(128 + sig);
    }).detach();
  });
}

}  // namespace driftlab::io
