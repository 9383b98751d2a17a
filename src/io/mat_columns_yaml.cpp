#include "driftlab/io/mat_columns_yaml.h"

namespace driftlab::io {

void LoadMatColumns(YamlMap& section, const std::string& format,
                    const std::vector<std::string>& layouts, MatColumns* out) {
  if (format != "mat") {
    if (section.Has("mat"))
      section.Error("mat", "applies to format: mat only (format is '" + format + "')");
    section.Child("mat");  // marked as read: reported once, above
    return;
  }
  if (!section.Has("mat"))
    section.Error("mat",
                  "missing required key for format: mat (expected mat: {variable: NAME, "
                  "columns: {COLUMN: FIELD, ...}})");
  YamlMap m = section.Child("mat");
  m.Require("variable", &out->variable);
  m.Get("labels", &out->labels);
  out->layout = layouts.front();
  m.GetEnum("layout", layouts, &out->layout);
  m.Get("sample_on_change", &out->sample_on_change);
  if (!m.Has("columns")) m.Error("columns", "missing required key (layout column: MAT name)");
  YamlMap cols = m.Child("columns");
  for (const auto& kv : cols.node()) {
    const std::string key = kv.first.Scalar();
    std::string name;
    if (cols.Get(key, &name)) {
      if (name.empty())
        cols.Error(key, "expected a field name, a label or a 1-based column number");
      out->columns.emplace_back(key, name);
    }
  }
  if (cols.node().IsMap() && cols.node().size() == 0 && m.Has("columns"))
    m.Error("columns", "expected at least one column");
  cols.CheckUnknown();
  YamlMap scale = m.Child("scale");
  for (const auto& kv : scale.node()) {
    const std::string key = kv.first.Scalar();
    double factor = 1.0;
    if (scale.Get(key, &factor, Range::Symmetric(1.0e9))) {
      if (!(factor != 0.0)) scale.Error(key, "expected a non-zero factor");
      out->scale.emplace_back(key, factor);
    }
  }
  scale.CheckUnknown();
  m.CheckUnknown();
}

}  // namespace driftlab::io
