#include "batch_folder.h"

#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "driftlab/core/input_error.h"
#include "driftlab/harness/compare_options.h"
#include "driftlab/io/output_dir.h"
#include "driftlab/io/strict_yaml.h"
#include "driftlab/io/text_writer.h"
#include "estimator_factory.h"

namespace driftlab::cli {
namespace fs = std::filesystem;

namespace {

std::string Fnv1aHex(const std::string& bytes) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string Join(const std::vector<std::string>& v, const std::string& sep) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i ? sep : "") + v[i];
  return s;
}

std::string Lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string KnownMethodList() { return Join(KnownMethods(), "|"); }

/// Check a list of methods (unknown or repeated names) and record errors at `key` of `map`.
void CheckMethods(const std::vector<std::string>& methods, io::YamlMap& map,
                  const std::string& key) {
  const auto& known = KnownMethods();
  if (methods.empty()) map.Error(key, "expected at least one method");
  for (size_t i = 0; i < methods.size(); ++i) {
    if (std::find(known.begin(), known.end(), methods[i]) == known.end())
      map.Error(key, "unknown method '" + methods[i] + "' (expected " + KnownMethodList() + ")");
    for (size_t k = 0; k < i; ++k)
      if (methods[k] == methods[i]) map.Error(key, "method '" + methods[i] + "' is listed twice");
  }
}

/// The unfinished `<name>.tmp-*` folders of a flight, by file name.
std::vector<std::string> TempFolders(const std::string& dir, const std::string& name) {
  std::vector<std::string> out;
  std::error_code ec;
  const std::string prefix = name + ".tmp-";
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string n = it->path().filename().string();
    if (n.rfind(prefix, 0) == 0) out.push_back(n);
  }
  std::sort(out.begin(), out.end());
  return out;
}

struct FlightRecord {
  bool ok = false;
  std::string why;  // when !ok
  std::string name, flight_file, config_hash;
  std::vector<std::string> methods;
};

/// The record of a folder that holds a complete batch flight (compare marker, summary.json,
/// rows.csv, batch_flight.json); !ok with the reason otherwise.
FlightRecord ReadFlightRecord(const fs::path& folder) {
  FlightRecord r;
  std::error_code ec;
  if (!io::IsResultFolder(folder.string(), "compare")) {
    r.why = "not a driftlab compare result";
    return r;
  }
  for (const char* f : {"summary.json", kFlightRowsFile, kFlightRecordFile}) {
    if (!fs::is_regular_file(fs::symlink_status(folder / f, ec))) {
      r.why = std::string("no ") + f + " (not written by batch)";
      return r;
    }
  }
  try {
    const nlohmann::json j = nlohmann::json::parse(ReadAll((folder / kFlightRecordFile).string()));
    r.name = j.at("name").get<std::string>();
    r.flight_file = j.at("flight_file").get<std::string>();
    r.config_hash = j.at("config_fnv1a").get<std::string>();
    r.methods = j.at("methods").get<std::vector<std::string>>();
  } catch (const std::exception& e) {
    r.why = std::string("unreadable ") + kFlightRecordFile + ": " + e.what();
    return r;
  }
  r.ok = true;
  return r;
}

}  // namespace

std::string CsvField(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::vector<std::string> SplitCsvLine(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        out.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        out.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

std::string BadFlightNameReason(const std::string& name) {
  if (name.empty()) return "is empty";
  if (name == "." || name == "..") return "is '" + name + "', not a folder name";
  if (name.find('/') != std::string::npos || name.find('\\') != std::string::npos)
    return "holds a path separator: it must be a single folder name";
  for (unsigned char c : name)
    if (c < 0x20 || c == 0x7f) return "holds a control character";
  if (name[0] == '.') return "starts with '.' (a hidden folder)";
  if (name.find(".tmp-") != std::string::npos || name.find(".old-") != std::string::npos)
    return "holds '.tmp-' or '.old-' (the names of unfinished folders)";
  if (Lower(name) == "results.csv") return "is the name of the batch's own results.csv";
  if (name.size() > 200) return "is longer than 200 characters";
  return "";
}

Shard ParseShard(const std::string& text) {
  const std::string expected =
      "expected K/N with 0 <= K < N (e.g. $SLURM_ARRAY_TASK_ID/N for an array 0-(N-1)), got '" +
      text + "'";
  const size_t slash = text.find('/');
  auto whole = [](const std::string& s) {
    return !s.empty() && s.size() <= 7 && s.find_first_not_of("0123456789") == std::string::npos;
  };
  if (slash == std::string::npos || !whole(text.substr(0, slash)) || !whole(text.substr(slash + 1)))
    throw InputError("--shard", expected);
  Shard s;
  s.k = std::stoi(text.substr(0, slash));
  s.n = std::stoi(text.substr(slash + 1));
  if (s.n < 1 || s.n > 1000000 || s.k >= s.n) throw InputError("--shard", expected);
  return s;
}

Manifest LoadManifest(const std::string& path) {
  const YAML::Node root = io::LoadYamlFile(path);
  auto errors = std::make_shared<io::YamlErrors>(path);
  io::YamlMap top(root, "", errors);
  Manifest m;
  m.path = path;
  std::vector<std::string> files;
  top.Require("flights", &files);
  if (top.Get("methods", &m.methods)) CheckMethods(m.methods, top, "methods");
  top.CheckUnknown();
  if (files.empty() && top.Has("flights"))
    top.Error("flights", "expected at least one flight file");
  errors->ThrowIfAny();

  const YAML::Node list = root["flights"];
  std::map<std::string, size_t> by_file, by_name;  // canonical file / lower-case name -> index
  for (size_t i = 0; i < files.size(); ++i) {
    const YAML::Node at = list[i];
    const std::string key = "flights[" + std::to_string(i) + "]";
    fs::path p(files[i]);
    if (!p.is_absolute()) p = fs::path(path).parent_path() / p;
    ManifestFlight f;
    f.entry = files[i];
    f.path = p.lexically_normal().string();
    std::error_code ec;
    if (!fs::is_regular_file(f.path, ec)) {
      errors->Add(at, key, "file '" + f.path + "' does not exist");
      continue;
    }
    const std::string canonical = fs::canonical(f.path, ec).string();
    if (by_file.count(canonical)) {
      errors->Add(at, key,
                  "'" + files[i] + "' is listed twice (also flights[" +
                      std::to_string(by_file[canonical]) + "]): each flight once");
      continue;
    }
    by_file[canonical] = i;

    // The flight file's name and methods, without reading its data.
    const std::string text = ReadAll(f.path);
    f.config_hash = Fnv1aHex(text);
    const YAML::Node fy = io::LoadYamlFile(f.path);
    auto ferrors = std::make_shared<io::YamlErrors>(f.path);
    io::YamlMap ftop(fy, "", ferrors);
    f.name = fs::path(f.path).stem().string();
    const bool named = fy.IsMap() && fy["name"];
    if (named) ftop.Get("name", &f.name);
    f.methods = m.methods;
    if (f.methods.empty()) {
      f.methods = CompareOptions().methods;
      if (fy.IsMap() && fy["compare"] && fy["compare"].IsMap() && fy["compare"]["methods"]) {
        io::YamlMap c = ftop.Child("compare");
        c.Get("methods", &f.methods);
        CheckMethods(f.methods, c, "methods");
      }
    }
    const std::string why = BadFlightNameReason(f.name);
    if (!why.empty()) {
      const std::string what = "flight name '" + f.name + "' " + why +
                               " (each flight of a batch is written to the folder --out/<name>; " +
                               "flight " + std::to_string(i) + " of " + path + ")";
      if (!named) {
        errors->Add(at, key, "the file has no name: key and its file name gives " + what);
        continue;
      }
      ftop.Error("name", what);
    }
    ferrors->ThrowIfAny();
    const std::string folded = Lower(f.name);
    if (by_name.count(folded)) {
      const ManifestFlight& other = m.flights[by_name[folded]];
      const std::string same = other.name == f.name ? "is also" : "differs only in case from";
      const std::string what = "flight name '" + f.name + "' " + same + " the name of " +
                               other.path + ": their folders --out/" + f.name + " would collide";
      if (named)
        ftop.Error("name", what);
      else
        errors->Add(at, key, what + " (the file has no name: key)");
      ferrors->ThrowIfAny();
    }
    by_name[folded] = m.flights.size();
    m.flights.push_back(f);
  }
  errors->ThrowIfAny();
  return m;
}

FlightStatus InspectFlightFolder(const std::string& dir, const ManifestFlight& f) {
  FlightStatus s;
  const fs::path folder = fs::path(dir) / f.name;
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(folder, ec))) {
    const auto temps = TempFolders(dir, f.name);
    if (!temps.empty()) s.detail = "unfinished: " + Join(temps, ", ");
    return s;
  }
  const FlightRecord r = ReadFlightRecord(folder);
  if (!r.ok) {
    s.state = FlightState::kForeign;
    s.detail = r.why;
    return s;
  }
  if (r.methods != f.methods) {
    s.state = FlightState::kStale;
    s.detail = "run with methods " + Join(r.methods, ",") + ", the manifest asks for " +
               Join(f.methods, ",");
  } else if (r.config_hash != f.config_hash || r.name != f.name) {
    s.state = FlightState::kStale;
    s.detail = "its flight file " + f.path + " changed since it was run";
  } else {
    s.state = FlightState::kComplete;
  }
  return s;
}

Strays FindStrays(const std::string& dir, const Manifest& m) {
  Strays s;
  std::map<std::string, const ManifestFlight*> names, hashes;
  for (const ManifestFlight& f : m.flights) {
    names[f.name] = &f;
    hashes[f.config_hash] = &f;
  }
  std::vector<fs::path> entries;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    entries.push_back(it->path());
  std::sort(entries.begin(), entries.end());
  for (const fs::path& p : entries) {
    const std::string n = p.filename().string();
    if (names.count(n) || !BadFlightNameReason(n).empty()) continue;  // tmp, hidden, results.csv
    const FlightRecord r = ReadFlightRecord(p);
    if (!r.ok) continue;  // not a flight folder of a batch
    auto h = hashes.find(r.config_hash);
    if (h != hashes.end())
      s.duplicated.push_back(n + " (flight file " + h->second->path + " again: its folder is '" +
                             h->second->name + "')");
    else
      s.extra.push_back(n + " (flight file " + r.flight_file + ", not in the manifest)");
  }
  return s;
}

void WriteFlightRecord(const std::string& folder, const ManifestFlight& f,
                       const std::vector<ResultRow>& rows) {
  io::TextWriter w(folder + "/" + kFlightRowsFile);
  w.Line(ResultsCsvHeader());
  for (const ResultRow& r : rows) w.Line(ResultsCsvRow(r));
  w.Close();
  Json j;
  j["name"] = f.name;
  j["flight_file"] = fs::absolute(f.path).lexically_normal().string();
  j["manifest_entry"] = f.entry;
  j["config_fnv1a"] = f.config_hash;
  j["methods"] = f.methods;
  WriteJson(folder + "/" + kFlightRecordFile, j);
}

size_t MergeResults(const std::string& dir, const Manifest& m) {
  std::vector<std::string> missing, stale, foreign, bad_rows;
  std::vector<std::string> lines;
  for (const ManifestFlight& f : m.flights) {
    const FlightStatus st = InspectFlightFolder(dir, f);
    const std::string d = st.detail.empty() ? "" : " (" + st.detail + ")";
    switch (st.state) {
      case FlightState::kMissing:
        missing.push_back(f.name + d);
        continue;
      case FlightState::kStale:
        stale.push_back(f.name + d);
        continue;
      case FlightState::kForeign:
        foreign.push_back(f.name + d);
        continue;
      case FlightState::kComplete:
        break;
    }
    std::istringstream in(ReadAll(dir + "/" + f.name + "/" + kFlightRowsFile));
    std::string line;
    std::vector<std::string> rows;
    bool header_ok = std::getline(in, line) && line == ResultsCsvHeader();
    while (header_ok && std::getline(in, line)) rows.push_back(line);
    bool ok = header_ok && rows.size() == f.methods.size();
    for (size_t k = 0; ok && k < rows.size(); ++k) {
      const auto fields = SplitCsvLine(rows[k]);
      ok = fields.size() >= 2 && fields[0] == f.name && fields[1] == f.methods[k];
    }
    if (!ok) {
      bad_rows.push_back(f.name + " (" + kFlightRowsFile + " does not hold one row per method " +
                         Join(f.methods, ",") + ")");
      continue;
    }
    lines.insert(lines.end(), rows.begin(), rows.end());
  }
  const Strays strays = FindStrays(dir, m);
  std::string problems;
  auto list = [&problems](const char* what, const std::vector<std::string>& v) {
    if (v.empty()) return;
    problems += "\n  " + std::string(what) + " (" + std::to_string(v.size()) + "): ";
    problems += Join(v, "\n      ");
  };
  list("missing", missing);
  list("stale", stale);
  list("not a batch flight folder", foreign);
  list("bad rows", bad_rows);
  list("duplicated", strays.duplicated);
  list("extra", strays.extra);
  if (!problems.empty())
    throw InputError(dir, "does not hold each flight of " + m.path +
                              " exactly once; results.csv not written:" + problems);

  // Atomically: a reader never sees half a table.
  const std::string final_csv = dir + "/results.csv";
  char host[256] = {0};
  ::gethostname(host, sizeof host - 1);
  const std::string tmp =
      final_csv + ".tmp-" + std::string(host) + "-" + std::to_string(::getpid());
  {
    io::TextWriter w(tmp);
    w.Line(ResultsCsvHeader());
    for (const std::string& l : lines) w.Line(l);
    w.Close();
  }
  std::error_code ec;
  fs::rename(tmp, final_csv, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw std::runtime_error("cannot write " + final_csv + ": " + ec.message());
  }
  return lines.size();
}

}  // namespace driftlab::cli
