// libFuzzer target: the output-folder rules (issue 11) on arbitrary folder trees. The input
// builds a small tree of folders, files, result markers, FIFOs and symbolic links in a scratch
// folder, then asks for a result of some kind at one of its paths, with some of its files as
// inputs. Whatever the tree: a refused target changes nothing; an accepted one changes nothing
// outside the target (and a target is only replaced when it was empty or a result of the same
// kind holding no input); a committed result holds the marker and the new file; nothing
// temporary is left. A violation aborts (a finding).
#include <sys/stat.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "driftlab/core/input_error.h"
#include "driftlab/io/output_dir.h"

namespace fs = std::filesystem;

namespace {

const char* const kNames[] = {"a", "b", "a/c", "a/c/d", "out", "out/e", "b/out", "a/out"};
const char* const kKinds[] = {"compare", "ins", "batch"};
constexpr int kNumNames = sizeof kNames / sizeof kNames[0];

std::map<std::string, std::string> Snapshot(const fs::path& root) {
  std::map<std::string, std::string> out;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(root, ec), end; !ec && it != end; it.increment(ec)) {
    const fs::file_status st = fs::symlink_status(it->path());
    std::string what = std::to_string(static_cast<int>(st.type()));
    if (fs::is_regular_file(st)) {
      std::ifstream in(it->path());
      what += ":" + std::string(std::istreambuf_iterator<char>(in), {});
    }
    out[it->path().lexically_relative(root).string()] = what;
  }
  return out;
}

[[noreturn]] void Finding(const char* what, const std::string& path) {
  std::fprintf(stderr, "output_dir_fuzzer: %s: %s\n", what, path.c_str());
  std::abort();
}

bool Below(const std::string& path, const std::string& folder) {
  return path == folder || path.rfind(folder + "/", 0) == 0;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const fs::path root = "/tmp/driftlab_fuzz_out_" + std::to_string(::getpid());
  std::error_code ec;
  fs::remove_all(root, ec);
  fs::create_directories(root);
  // Build the tree: (op, name) byte pairs, the last three bytes choose target, kind, inputs.
  if (size < 3) return 0;
  const size_t ops = (size - 3) / 2;
  for (size_t i = 0; i < ops && i < 24; ++i) {
    const fs::path p = root / kNames[data[2 * i + 1] % kNumNames];
    switch (data[2 * i] % 6) {
      case 0:
        fs::create_directories(p, ec);
        break;
      case 1:
        std::ofstream(p) << "user data " << i;
        break;
      case 2:
        fs::create_directories(p, ec);
        std::ofstream(p / driftlab::io::kResultMarker)
            << "driftlab result: " << kKinds[data[2 * i] / 6 % 3] << "\n";
        break;
      case 3:
        ::mkfifo(p.c_str(), 0600);
        break;
      case 4:
        fs::create_symlink(root / kNames[(data[2 * i + 1] / kNumNames) % kNumNames], p, ec);
        break;
      case 5:
        std::ofstream(p / "input.csv") << "input " << i;
        break;
    }
  }
  const fs::path target = root / kNames[data[size - 3] % kNumNames];
  // Folders of the path may be symbolic links: judge by where the target really is.
  const std::string target_rel =
      fs::weakly_canonical(target, ec).lexically_relative(fs::canonical(root)).string();
  const std::string kind = kKinds[data[size - 2] % 3];
  std::vector<std::string> inputs;
  for (int k = 0; k < kNumNames; ++k)
    if (data[size - 1] & (1u << (k % 8)))
      inputs.push_back((root / kNames[k] / "input.csv").string());
  const auto before = Snapshot(root);

  bool accepted = false, committed = false;
  try {
    driftlab::io::OutputDir dir(target.string(), kind, inputs);
    accepted = true;
    std::ofstream(dir.File("result.txt")) << "new";
    if (data[size - 1] & 0x80) {
      dir.Commit();
      committed = true;
    }
  } catch (const driftlab::InputError&) {
  } catch (const std::runtime_error&) {
    // e.g. the parent path runs through a FIFO: refused without a change, checked below
  }
  const auto after = Snapshot(root);
  if (!accepted && after != before) Finding("a refusal changed something", target_rel);
  for (const auto& [path, what] : before) {
    if (Below(path, target_rel)) continue;
    auto it = after.find(path);
    if (it == after.end() || it->second != what) Finding("touched outside the target", path);
  }
  for (const auto& [path, what] : after) {
    if (path.find(".tmp-") != std::string::npos || path.find(".old-") != std::string::npos)
      Finding("something temporary left", path);
    // Written outside the target: only the missing parent folders of the target may appear.
    if (!Below(path, target_rel) && !before.count(path) && !Below(target_rel, path))
      Finding("written outside the target", path);
  }
  if (committed) {
    if (!driftlab::io::IsResultFolder(target.string(), kind)) Finding("no result", target_rel);
    // What was replaced was empty or a result of this kind without an input inside.
    bool had_user_data = false;
    for (const auto& [path, what] : before)
      if (Below(path, target_rel) && path != target_rel &&
          path != target_rel + "/" + driftlab::io::kResultMarker)
        had_user_data = true;
    const auto marker = before.find(target_rel + "/" + driftlab::io::kResultMarker);
    const bool same_kind = marker != before.end() &&
                           marker->second.find("driftlab result: " + kind) != std::string::npos;
    if (had_user_data && !same_kind) Finding("replaced a folder of the user's", target_rel);
    for (const std::string& in : inputs)
      if (before.count(fs::path(in).lexically_relative(root).string()) &&
          Below(fs::path(in).lexically_relative(root).string(), target_rel))
        Finding("replaced a folder holding an input", in);
  }
  return 0;
}
