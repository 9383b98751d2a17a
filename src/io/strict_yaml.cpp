#include "driftlab/io/strict_yaml.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "driftlab/core/input_error.h"
#include "driftlab/io/input_file.h"

namespace driftlab::io {

void YamlErrors::Add(const YAML::Node& near, const std::string& key_path, const std::string& what) {
  std::ostringstream os;
  os << file_;
  if (near.IsDefined() && near.Mark().line >= 0) os << ":" << near.Mark().line + 1;
  os << ": " << key_path << ": " << what;
  messages_.push_back(os.str());
}

void YamlErrors::ThrowIfAny() const {
  if (messages_.empty()) return;
  std::string all;
  for (size_t i = 0; i < messages_.size(); ++i) all += (i ? "\n" : "") + messages_[i];
  throw InputError(all);
}

YamlMap::YamlMap(YAML::Node node, std::string path, std::shared_ptr<YamlErrors> errors)
    : node_(std::move(node)), path_(std::move(path)), errors_(std::move(errors)) {}

std::string YamlMap::KeyPath(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

bool YamlMap::Has(const std::string& key) const {
  return node_.IsMap() && node_[key].IsDefined() && !node_[key].IsNull();
}

YAML::Node YamlMap::Lookup(const std::string& key) {
  used_.push_back(key);
  if (!node_.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
  return node_[key];
}

void YamlMap::Missing(const std::string& key) {
  used_.push_back(key);
  errors_->Add(node_, KeyPath(key), "missing required key");
}

void YamlMap::Error(const std::string& key, const std::string& what) {
  YAML::Node n = node_.IsMap() && node_[key].IsDefined() ? node_[key] : node_;
  errors_->Add(n, key.empty() ? path_ : KeyPath(key), what);
}

namespace {
bool ParseDouble(const YAML::Node& n, double* out) {
  if (!n.IsScalar()) return false;
  const std::string s = n.Scalar();
  try {
    size_t pos = 0;
    const double v = std::stod(s, &pos);
    if (pos != s.size() || !std::isfinite(v)) return false;
    *out = v;
    return true;
  } catch (...) {
    return false;
  }
}
std::string Describe(const YAML::Node& n) {
  if (n.IsScalar()) return driftlab::QuoteForMessage(n.Scalar());
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a mapping";
  return "nothing";
}
std::string FormatNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}
}  // namespace

std::string Range::Str() const {
  return std::string(lo_open ? "(" : "[") + FormatNumber(lo) + ", " + FormatNumber(hi) +
         (hi_open ? ")" : "]");
}

bool YamlMap::Get(const std::string& key, double* out, const Range& r) {
  double v = 0.0;
  if (!Get(key, &v)) return false;
  if (!r.Contains(v)) {
    errors_->Add(node_[key], KeyPath(key),
                 "expected a number in " + r.Str() + ", got " + FormatNumber(v));
    return false;
  }
  *out = v;
  return true;
}

bool YamlMap::Get(const std::string& key, long* out, const Range& r) {
  long v = 0;
  if (!Get(key, &v)) return false;
  if (!r.Contains(static_cast<double>(v))) {
    errors_->Add(node_[key], KeyPath(key),
                 "expected an integer in " + r.Str() + ", got " + std::to_string(v));
    return false;
  }
  *out = v;
  return true;
}

bool YamlMap::Get(const std::string& key, int* out, const Range& r) {
  long v = *out;
  if (!Get(key, &v, r)) return false;
  *out = static_cast<int>(v);
  return true;
}

bool YamlMap::Get(const std::string& key, Vec3* out, const Range& r) {
  Vec3 v;
  if (!Get(key, &v)) return false;
  for (int i = 0; i < 3; ++i) {
    if (!r.Contains(v[i])) {
      errors_->Add(node_[key], KeyPath(key),
                   "expected each of the 3 numbers in " + r.Str() + ", got " + FormatNumber(v[i]));
      return false;
    }
  }
  *out = v;
  return true;
}

bool YamlMap::Get(const std::string& key, double* out) {
  YAML::Node n = Lookup(key);
  if (!n.IsDefined() || n.IsNull()) return false;
  double v;
  if (!ParseDouble(n, &v)) {
    errors_->Add(n, KeyPath(key), "expected a finite number, got " + Describe(n));
    return false;
  }
  *out = v;
  return true;
}

bool YamlMap::Get(const std::string& key, long* out) {
  YAML::Node n = Lookup(key);
  if (!n.IsDefined() || n.IsNull()) return false;
  double v;
  if (!ParseDouble(n, &v) || v != std::floor(v) || std::abs(v) > 9e15) {
    errors_->Add(n, KeyPath(key), "expected an integer, got " + Describe(n));
    return false;
  }
  *out = static_cast<long>(v);
  return true;
}

bool YamlMap::Get(const std::string& key, int* out) {
  long v = *out;
  if (!Get(key, &v)) return false;
  *out = static_cast<int>(v);
  return true;
}

bool YamlMap::Get(const std::string& key, bool* out) {
  YAML::Node n = Lookup(key);
  if (!n.IsDefined() || n.IsNull()) return false;
  const std::string s = n.IsScalar() ? n.Scalar() : "";
  if (s == "true" || s == "yes" || s == "on") {
    *out = true;
  } else if (s == "false" || s == "no" || s == "off") {
    *out = false;
  } else {
    errors_->Add(n, KeyPath(key), "expected true or false, got " + Describe(n));
    return false;
  }
  return true;
}

bool YamlMap::Get(const std::string& key, std::string* out) {
  YAML::Node n = Lookup(key);
  if (!n.IsDefined() || n.IsNull()) return false;
  if (!n.IsScalar()) {
    errors_->Add(n, KeyPath(key), "expected a string, got " + Describe(n));
    return false;
  }
  *out = n.Scalar();
  return true;
}

bool YamlMap::Get(const std::string& key, std::vector<double>* out) {
  YAML::Node n = Lookup(key);
  if (!n.IsDefined() || n.IsNull()) return false;
  if (!n.IsSequence()) {
    errors_->Add(n, KeyPath(key), "expected a list of numbers, got " + Describe(n));
    return false;
  }
  std::vector<double> v;
  for (const auto& e : n) {
    double x;
    if (!ParseDouble(e, &x)) {
      errors_->Add(e, KeyPath(key), "expected a finite number in the list, got " + Describe(e));
      return false;
    }
    v.push_back(x);
  }
  *out = v;
  return true;
}

bool YamlMap::Get(const std::string& key, std::vector<std::string>* out) {
  YAML::Node n = Lookup(key);
  if (!n.IsDefined() || n.IsNull()) return false;
  if (!n.IsSequence()) {
    errors_->Add(n, KeyPath(key), "expected a list of strings, got " + Describe(n));
    return false;
  }
  std::vector<std::string> v;
  for (const auto& e : n) {
    if (!e.IsScalar()) {
      errors_->Add(e, KeyPath(key), "expected a string in the list, got " + Describe(e));
      return false;
    }
    v.push_back(e.Scalar());
  }
  *out = v;
  return true;
}

bool YamlMap::Get(const std::string& key, Vec3* out) {
  std::vector<double> v;
  YAML::Node n = node_.IsMap() ? node_[key] : YAML::Node();
  if (!Get(key, &v)) return false;
  if (v.size() != 3) {
    errors_->Add(n, KeyPath(key),
                 "expected a list of 3 numbers [x, y, z], got " + std::to_string(v.size()));
    return false;
  }
  *out = Vec3(v[0], v[1], v[2]);
  return true;
}

bool YamlMap::GetEnum(const std::string& key, const std::vector<std::string>& allowed,
                      std::string* out) {
  std::string s;
  if (!Get(key, &s)) return false;
  if (std::find(allowed.begin(), allowed.end(), s) == allowed.end()) {
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : "|") + a;
    Error(key, "expected one of " + list + ", got '" + s + "'");
    return false;
  }
  *out = s;
  return true;
}

YamlMap YamlMap::Child(const std::string& key) {
  YAML::Node n = Lookup(key);
  if (n.IsDefined() && !n.IsNull() && !n.IsMap()) {
    errors_->Add(n, KeyPath(key), "expected a mapping, got " + Describe(n));
    return YamlMap(YAML::Node(YAML::NodeType::Map), KeyPath(key), errors_);
  }
  if (!n.IsDefined() || n.IsNull()) n = YAML::Node(YAML::NodeType::Map);
  return YamlMap(n, KeyPath(key), errors_);
}

std::vector<YamlMap> YamlMap::ChildList(const std::string& key) {
  YAML::Node n = Lookup(key);
  std::vector<YamlMap> out;
  if (!n.IsDefined() || n.IsNull()) return out;
  if (!n.IsSequence()) {
    errors_->Add(n, KeyPath(key), "expected a list of mappings, got " + Describe(n));
    return out;
  }
  for (size_t i = 0; i < n.size(); ++i) {
    const std::string p = KeyPath(key) + "[" + std::to_string(i) + "]";
    if (!n[i].IsMap()) {
      errors_->Add(n[i], p, "expected a mapping, got " + Describe(n[i]));
      continue;
    }
    out.emplace_back(n[i], p, errors_);
  }
  return out;
}

void YamlMap::CheckUnknown() {
  if (!node_.IsMap()) return;
  for (const auto& kv : node_) {
    const std::string k = kv.first.Scalar();
    if (std::find(used_.begin(), used_.end(), k) == used_.end()) {
      std::string known;
      for (const auto& u : used_) {
        if (known.find(" " + u + ",") == std::string::npos) known += " " + u + ",";
      }
      if (!known.empty()) known.pop_back();
      errors_->Add(kv.first, KeyPath(k.size() > 60 ? k.substr(0, 60) + "..." : k),
                   "unknown key (known here:" + known + ")");
    }
  }
}

namespace {

/// yaml-cpp keeps every pair of a mapping but looks up the first: a key given twice would be
/// silently ignored the second time (an appended override). Refuse it, naming both lines.
void CheckDuplicateKeys(const YAML::Node& n, const std::string& path, const std::string& where,
                        int depth) {
  if (depth > 64) return;  // deeper than any driftlab file; the YAML parser bounds it anyway
  if (n.IsMap()) {
    std::vector<std::pair<std::string, int>> seen;
    for (const auto& kv : n) {
      const std::string key_path =
          kv.first.IsScalar() ? (where.empty() ? "" : where + ".") + kv.first.Scalar() : where;
      if (kv.first.IsScalar()) {
        const int line = kv.first.Mark().line + 1;
        for (const auto& s : seen)
          if (s.first == kv.first.Scalar())
            throw InputError(path + ":" + std::to_string(line),
                             key_path + ": key given twice (first on line " +
                                 std::to_string(s.second) + "); remove one of them");
        seen.emplace_back(kv.first.Scalar(), line);
      }
      CheckDuplicateKeys(kv.second, path, key_path, depth + 1);
    }
  } else if (n.IsSequence()) {
    for (size_t i = 0; i < n.size(); ++i)
      CheckDuplicateKeys(n[i], path, where + "[" + std::to_string(i) + "]", depth + 1);
  }
}

}  // namespace

YAML::Node LoadYamlFile(const std::string& path) {
  RequireRegularFile(path);
  std::ifstream in(path);
  if (!in) throw InputError(path, "cannot open file (does it exist?)");
  try {
    YAML::Node n = YAML::Load(in);
    if (!n.IsMap()) throw InputError(path, "expected a YAML mapping at the top level");
    CheckDuplicateKeys(n, path, "", 0);
    return n;
  } catch (const YAML::Exception& e) {
    throw InputError(path + ":" + std::to_string(e.mark.line + 1), "YAML syntax error: " + e.msg);
  }
}

}  // namespace driftlab::io
