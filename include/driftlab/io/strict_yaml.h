// One strict YAML reader: typed getters that record every bad or unknown key of a document and
// report them all at once ("file:line: key.path: what was expected").
#pragma once

#include <yaml-cpp/yaml.h>

#include <memory>
#include <string>
#include <vector>

#include "driftlab/core/rotation.h"

namespace driftlab::io {

/// A closed or half-open interval of accepted values, as printed in messages: "[0, 10]",
/// "(0, 1000]". Every numeric key has one (issue 11: no finite-but-absurd value reaches a method).
struct Range {
  double lo = 0.0, hi = 0.0;
  bool lo_open = false, hi_open = false;
  bool Contains(double v) const {
    return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
  std::string Str() const;
  /// (0, hi]
  static Range Positive(double hi) { return {0.0, hi, true, false}; }
  /// [0, hi]
  static Range NonNegative(double hi) { return {0.0, hi, false, false}; }
  /// [-m, m]
  static Range Symmetric(double m) { return {-m, m, false, false}; }
  static Range Closed(double lo, double hi) { return {lo, hi, false, false}; }
};

class YamlErrors {
 public:
  explicit YamlErrors(std::string file) : file_(std::move(file)) {}
  void Add(const YAML::Node& near, const std::string& key_path, const std::string& what);
  bool empty() const { return messages_.empty(); }
  /// Throws InputError with every collected message, one per line.
  void ThrowIfAny() const;
  const std::string& file() const { return file_; }

 private:
  std::string file_;
  std::vector<std::string> messages_;
};

/// A mapping being read. Every key that is read is marked; CheckUnknown() reports the rest.
class YamlMap {
 public:
  YamlMap(YAML::Node node, std::string path, std::shared_ptr<YamlErrors> errors);

  bool Has(const std::string& key) const;
  /// Optional scalars: leave *out unchanged when absent; record an error on a wrong type.
  bool Get(const std::string& key, double* out);
  bool Get(const std::string& key, int* out);
  bool Get(const std::string& key, long* out);
  bool Get(const std::string& key, bool* out);
  bool Get(const std::string& key, std::string* out);
  bool Get(const std::string& key, Vec3* out);
  bool Get(const std::string& key, std::vector<double>* out);
  bool Get(const std::string& key, std::vector<std::string>* out);
  /// Range-checked numbers (a Vec3 or list: each element): an error names the key, the line,
  /// the interval and the value.
  bool Get(const std::string& key, double* out, const Range& r);
  bool Get(const std::string& key, int* out, const Range& r);
  bool Get(const std::string& key, long* out, const Range& r);
  bool Get(const std::string& key, Vec3* out, const Range& r);
  /// One of `allowed`.
  bool GetEnum(const std::string& key, const std::vector<std::string>& allowed, std::string* out);
  /// Required versions record "missing required key" when absent.
  template <typename T>
  void Require(const std::string& key, T* out) {
    if (!Has(key)) {
      Missing(key);
      return;
    }
    Get(key, out);
  }
  template <typename T>
  void Require(const std::string& key, T* out, const Range& r) {
    if (!Has(key)) {
      Missing(key);
      return;
    }
    Get(key, out, r);
  }
  /// A child mapping (empty map when absent); records an error if present but not a map.
  YamlMap Child(const std::string& key);
  /// A child sequence of mappings.
  std::vector<YamlMap> ChildList(const std::string& key);
  /// Record every key of this map that no getter asked for.
  void CheckUnknown();
  /// Record a custom error at this map or one of its keys.
  void Error(const std::string& key, const std::string& what);

  const std::string& path() const { return path_; }
  std::shared_ptr<YamlErrors> errors() const { return errors_; }
  const YAML::Node& node() const { return node_; }

 private:
  std::string KeyPath(const std::string& key) const;
  void Missing(const std::string& key);
  YAML::Node Lookup(const std::string& key);

  YAML::Node node_;
  std::string path_;
  std::shared_ptr<YamlErrors> errors_;
  std::vector<std::string> used_;
};

/// Load a YAML file; parse errors become InputError with file:line. The file must be a regular
/// file; a key given twice in one mapping is an error naming both lines.
YAML::Node LoadYamlFile(const std::string& path);

}  // namespace driftlab::io
