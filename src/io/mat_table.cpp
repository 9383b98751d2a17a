#include "driftlab/io/mat_table.h"

#include <matio.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>

#include "driftlab/core/input_error.h"
#include "driftlab/io/csv_reader.h"
#include "driftlab/io/input_file.h"

namespace driftlab::io {
namespace {

struct MatCloser {
  void operator()(mat_t* m) const { Mat_Close(m); }
};
struct VarFreer {
  void operator()(matvar_t* v) const { Mat_VarFree(v); }
};
using MatFile = std::unique_ptr<mat_t, MatCloser>;
using MatVar = std::unique_ptr<matvar_t, VarFreer>;

bool IsNumeric(const matvar_t* v) {
  switch (v->class_type) {
    case MAT_C_DOUBLE:
    case MAT_C_SINGLE:
    case MAT_C_INT8:
    case MAT_C_UINT8:
    case MAT_C_INT16:
    case MAT_C_UINT16:
    case MAT_C_INT32:
    case MAT_C_UINT32:
    case MAT_C_INT64:
    case MAT_C_UINT64:
      return true;
    default:
      return false;
  }
}

/// Element i (column-major) of a real numeric variable as a double.
double ValueAt(const matvar_t* v, size_t i) {
  switch (v->class_type) {
    case MAT_C_DOUBLE:
      return static_cast<const double*>(v->data)[i];
    case MAT_C_SINGLE:
      return static_cast<const float*>(v->data)[i];
    case MAT_C_INT8:
      return static_cast<const std::int8_t*>(v->data)[i];
    case MAT_C_UINT8:
      return static_cast<const std::uint8_t*>(v->data)[i];
    case MAT_C_INT16:
      return static_cast<const std::int16_t*>(v->data)[i];
    case MAT_C_UINT16:
      return static_cast<const std::uint16_t*>(v->data)[i];
    case MAT_C_INT32:
      return static_cast<const std::int32_t*>(v->data)[i];
    case MAT_C_UINT32:
      return static_cast<const std::uint32_t*>(v->data)[i];
    case MAT_C_INT64:
      return static_cast<double>(static_cast<const std::int64_t*>(v->data)[i]);
    case MAT_C_UINT64:
      return static_cast<double>(static_cast<const std::uint64_t*>(v->data)[i]);
    default:
      return std::nan("");
  }
}

size_t Elements(const matvar_t* v) {
  size_t n = 1;
  for (int d = 0; d < v->rank; ++d) n *= v->dims[d];
  return n;
}

std::string Dims(const matvar_t* v) {
  std::string s;
  for (int d = 0; d < v->rank; ++d) s += (d ? "x" : "") + std::to_string(v->dims[d]);
  return s;
}

/// A char array (a cell of a label list) as a string.
std::string CharString(const matvar_t* v) {
  std::string s;
  if (v == nullptr || v->class_type != MAT_C_CHAR || v->data == nullptr) return s;
  const size_t n = Elements(v);
  for (size_t i = 0; i < n; ++i) {
    unsigned code = 0;
    if (v->data_size == 1)
      code = static_cast<const unsigned char*>(v->data)[i];
    else if (v->data_size == 2)
      code = static_cast<const std::uint16_t*>(v->data)[i];
    else if (v->data_size == 4)
      code = static_cast<const std::uint32_t*>(v->data)[i];
    s += code < 0x80 ? static_cast<char>(code) : '?';
  }
  while (!s.empty() && (s.back() == ' ' || s.back() == '\0')) s.pop_back();
  return s;
}

std::vector<std::string> VariableNames(mat_t* mat) {
  std::vector<std::string> names;
  Mat_Rewind(mat);
  while (matvar_t* v = Mat_VarReadNextInfo(mat)) {
    if (v->name != nullptr) names.emplace_back(v->name);
    Mat_VarFree(v);
  }
  return names;
}

/// Names found in the file, for a message: each quoted (escaped, cut to 60 characters), at most
/// 40 of them.
std::string Join(const std::vector<std::string>& names) {
  constexpr size_t kMax = 40;
  std::string s;
  for (size_t i = 0; i < names.size() && i < kMax; ++i)
    s += (s.empty() ? "" : ", ") + QuoteForMessage(names[i]);
  if (names.size() > kMax) s += ", ... (" + std::to_string(names.size() - kMax) + " more)";
  return s.empty() ? "none" : s;
}

bool IsColumnNumber(const std::string& s) {
  if (s.empty() || s.size() > 6) return false;
  for (char c : s)
    if (c < '0' || c > '9') return false;
  return true;
}

}  // namespace

MatTable::MatTable(std::string path, const MatColumns& c)
    : path_(std::move(path)), variable_(c.variable) {
  RequireRegularFile(path_);
  MatFile mat(Mat_Open(path_.c_str(), MAT_ACC_RDONLY));
  if (!mat)
    throw InputError(path_, "not a MAT file that matio can read (expected MATLAB v5, v7 or v7.3)");
  const std::string where = "variable '" + c.variable + "'";
  MatVar var(Mat_VarRead(mat.get(), c.variable.c_str()));
  if (!var)
    throw InputError(path_,
                     "no " + where + " (the file has: " + Join(VariableNames(mat.get())) + ")");
  if (var->isComplex) throw InputError(path_, where + " is complex: expected real numbers");

  // Resolves a field/label/number to a column: a pointer into a struct field or a matrix column.
  struct Source {
    const matvar_t* v = nullptr;
    size_t offset = 0;  // first element
  };
  std::vector<std::string> labels;
  const bool is_struct = var->class_type == MAT_C_STRUCT;
  if (is_struct) {
    if (Elements(var.get()) != 1)
      throw InputError(path_, where + " is a " + Dims(var.get()) +
                                  " struct array: expected one struct of column vectors");
  } else if (IsNumeric(var.get())) {
    if (var->rank != 2)
      throw InputError(path_, where + " has " + std::to_string(var->rank) +
                                  " dimensions: expected a matrix with one row per sample");
    n_rows_ = var->dims[0];
  } else {
    throw InputError(path_, where + " is neither a numeric matrix nor a struct of columns");
  }
  MatVar label_var;
  if (!c.labels.empty()) {
    if (is_struct)
      throw InputError(path_, "labels '" + c.labels + "' apply to a matrix; " + where +
                                  " is a struct (its fields are named)");
    label_var.reset(Mat_VarRead(mat.get(), c.labels.c_str()));
    if (!label_var || label_var->class_type != MAT_C_CELL)
      throw InputError(path_, "no cell array '" + c.labels + "' of column labels (the file has: " +
                                  Join(VariableNames(mat.get())) + ")");
    const size_t n = Elements(label_var.get());
    for (size_t i = 0; i < n; ++i)
      labels.push_back(CharString(Mat_VarGetCell(label_var.get(), static_cast<int>(i))));
  }
  auto resolve = [&](const std::string& key, const std::string& name) -> Source {
    if (is_struct) {
      const matvar_t* f = Mat_VarGetStructFieldByName(var.get(), name.c_str(), 0);
      if (f == nullptr) {
        std::vector<std::string> fields;
        const unsigned nf = Mat_VarGetNumberOfFields(var.get());
        char* const* fn = Mat_VarGetStructFieldnames(var.get());
        for (unsigned i = 0; i < nf && fn != nullptr; ++i) fields.emplace_back(fn[i]);
        throw InputError(path_, "column '" + key + "': " + where + " has no field '" + name +
                                    "' (its fields: " + Join(fields) + ")");
      }
      if (!IsNumeric(f) || f->isComplex || f->rank != 2 || (f->dims[0] != 1 && f->dims[1] != 1) ||
          f->data == nullptr)
        throw InputError(path_, "column '" + key + "': field '" + c.variable + "." + name +
                                    "' is not a real numeric vector (" + Dims(f) + ")");
      const size_t n = Elements(f);
      if (n_rows_ == 0) n_rows_ = n;
      if (n != n_rows_)
        throw InputError(path_, "column '" + key + "': field '" + c.variable + "." + name +
                                    "' has " + std::to_string(n) + " samples, expected " +
                                    std::to_string(n_rows_) + " as the fields before it");
      return {f, 0};
    }
    size_t col = 0;
    if (IsColumnNumber(name)) {
      col = std::stoul(name);
      if (col < 1 || col > var->dims[1])
        throw InputError(path_, "column '" + key + "': column " + name + " of " + where +
                                    " does not exist (it has " + std::to_string(var->dims[1]) +
                                    " columns)");
      --col;
    } else {
      if (labels.empty())
        throw InputError(path_, "column '" + key + "': '" + name +
                                    "' is a name, but no labels are given for the matrix " + where +
                                    " (give mat.labels, or the column's number)");
      size_t i = 0;
      while (i < labels.size() && labels[i] != name) ++i;
      if (i == labels.size())
        throw InputError(path_, "column '" + key + "': no label '" + name + "' in '" + c.labels +
                                    "' (its labels: " + Join(labels) + ")");
      if (i >= var->dims[1])
        throw InputError(path_, "column '" + key + "': label '" + name + "' is column " +
                                    std::to_string(i + 1) + ", but " + where + " has " +
                                    std::to_string(var->dims[1]) + " columns");
      col = i;
    }
    return {var.get(), col * var->dims[0]};
  };
  auto copy = [&](const Source& s) {
    std::vector<double> out(n_rows_);
    for (size_t i = 0; i < n_rows_; ++i) out[i] = ValueAt(s.v, s.offset + i);
    return out;
  };

  if (c.columns.empty()) throw InputError(path_, "no columns named for " + where);
  for (const auto& [key, name] : c.columns) {
    for (const std::string& h : header_)
      if (h == key) throw InputError(path_, "column '" + key + "' is named twice");
    header_.push_back(key);
    data_.push_back(copy(resolve(key, name)));
  }
  for (const auto& [key, factor] : c.scale) {
    const int i = Find(key);
    if (i < 0)
      throw InputError(path_, "scale of column '" + key + "', which is not among the columns");
    for (double& x : data_[i]) x *= factor;
  }
  if (!c.sample_on_change.empty()) change_ = copy(resolve("sample_on_change", c.sample_on_change));
}

int MatTable::Find(std::string_view name) const {
  for (size_t i = 0; i < header_.size(); ++i)
    if (header_[i] == name) return static_cast<int>(i);
  return -1;
}

int MatTable::Require(std::string_view name) const {
  const int i = Find(name);
  if (i < 0) {
    std::string have;
    for (const auto& h : header_) have += (have.empty() ? "" : ",") + h;
    throw InputError(path_, "missing column '" + std::string(name) +
                                "' among the mat.columns given (" + QuoteForMessage(have) + ")");
  }
  return i;
}

bool MatTable::Next() {
  while (true) {
    if (started_) ++row_;
    started_ = true;
    if (row_ >= n_rows_) return false;
    if (!change_.empty() && row_ > 0 && change_[row_] == change_[row_ - 1]) continue;
    ++rows_;
    return true;
  }
}

std::string MatTable::Where() const {
  return path_ + ": variable '" + variable_ + "' row " + std::to_string(line());
}

void MatTable::Fail(const std::string& what) const { throw InputError(Where(), what); }

double MatTable::Number(int col) const {
  const double v = data_[col][row_];
  if (!std::isfinite(v)) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    Fail("column '" + header_[col] + "': expected a finite number, got " + buf);
  }
  return v;
}

double MatTable::NumberIn(int col, double lo, double hi, const char* unit) const {
  const double v = Number(col);
  if (!(v >= lo && v <= hi)) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "': %.6g %s is outside the accepted range [%.6g, %.6g] %s", v,
                  unit, lo, hi, unit);
    Fail("column '" + header_[col] + buf);
  }
  return v;
}

double MatTable::Time(int col) const {
  return NumberIn(col, -CsvReader::kMaxAbsTimeS, CsvReader::kMaxAbsTimeS, "s");
}

double MatTable::NumberOr(int col, double fallback) const {
  if (col < 0) return fallback;
  return Number(col);
}

}  // namespace driftlab::io
