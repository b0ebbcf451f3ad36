// Writes MATLAB .mat files with matio for the tests, laid out as the TTC
// distributes its runs (docs/data.md, "MATLAB .mat run files").

#ifndef TIREFIT_TESTS_MAT_WRITER_H_
#define TIREFIT_TESTS_MAT_WRITER_H_

#include <matio.h>

#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tirefit/io/dataset.h"

namespace tirefit::testing {

// A char row variable holding `text`, as scipy writes them (UTF-8) or as
// MATLAB does (UTF-16 code units).
inline matvar_t* CharVariable(const char* name, const std::string& text, bool utf16 = false) {
  size_t dims[2] = {1, text.size()};
  if (!utf16) {
    return Mat_VarCreate(name, MAT_C_CHAR, MAT_T_UTF8, 2, dims, const_cast<char*>(text.data()), 0);
  }
  std::vector<uint16_t> units(text.begin(), text.end());
  return Mat_VarCreate(name, MAT_C_CHAR, MAT_T_UINT16, 2, dims, units.data(), 0);
}

// A 1xN cell array of strings.
inline matvar_t* TextCells(const char* name, const std::vector<std::string>& texts, bool utf16) {
  size_t dims[2] = {1, texts.size()};
  std::vector<matvar_t*> cells;
  for (const std::string& text : texts) cells.push_back(CharVariable(nullptr, text, utf16));
  return Mat_VarCreate(name, MAT_C_CELL, MAT_T_CELL, 2, dims, cells.data(), 0);
}

// Writes variables to a .mat file of one version; each Add* writes at once,
// in the order called.
class MatWriter {
 public:
  MatWriter(const std::string& path, mat_ft version, bool compressed = false)
      : mat_(Mat_CreateVer(path.c_str(), nullptr, version)),
        compression_(compressed ? MAT_COMPRESSION_ZLIB : MAT_COMPRESSION_NONE) {
    EXPECT_NE(mat_, nullptr) << path;
  }
  ~MatWriter() { Close(); }

  void Close() {
    if (mat_ != nullptr) Mat_Close(mat_);
    mat_ = nullptr;
  }

  // A column vector (Nx1) of class `class_type` holding `values` of type T.
  template <typename T>
  void AddVector(const char* name, const std::vector<T>& values, matio_classes class_type,
                 matio_types data_type, bool row = false) {
    size_t dims[2] = {row ? 1 : values.size(), row ? values.size() : 1};
    Write(Mat_VarCreate(name, class_type, data_type, 2, dims, const_cast<T*>(values.data()), 0));
  }
  void AddDoubles(const char* name, const std::vector<double>& values, bool row = false) {
    AddVector(name, values, MAT_C_DOUBLE, MAT_T_DOUBLE, row);
  }
  void AddMatrix(const char* name, size_t rows, size_t columns) {
    std::vector<double> values(rows * columns, 1.0);
    size_t dims[2] = {rows, columns};
    Write(Mat_VarCreate(name, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, values.data(), 0));
  }
  void AddComplex(const char* name, const std::vector<double>& re, const std::vector<double>& im) {
    mat_complex_split_t split = {const_cast<double*>(re.data()), const_cast<double*>(im.data())};
    size_t dims[2] = {re.size(), 1};
    Write(Mat_VarCreate(name, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, &split, MAT_F_COMPLEX));
  }
  void AddSparseColumn(const char* name, size_t rows) {
    std::vector<double> values(rows, 1.0);
    std::vector<mat_uint32_t> ir(rows), jc = {0, static_cast<mat_uint32_t>(rows)};
    for (size_t i = 0; i < rows; ++i) ir[i] = static_cast<mat_uint32_t>(i);
    mat_sparse_t sparse = {};
    sparse.nzmax = static_cast<mat_uint32_t>(rows);
    sparse.ir = ir.data();
    sparse.nir = static_cast<mat_uint32_t>(rows);
    sparse.jc = jc.data();
    sparse.njc = 2;
    sparse.ndata = static_cast<mat_uint32_t>(rows);
    sparse.data = values.data();
    size_t dims[2] = {rows, 1};
    Write(Mat_VarCreate(name, MAT_C_SPARSE, MAT_T_DOUBLE, 2, dims, &sparse, 0));
  }
  void AddText(const char* name, const std::string& text) { Write(CharVariable(name, text)); }
  // The TTC's struct `channel` of cell arrays `name` and `units`.
  void AddChannelList(const std::vector<std::string>& names, const std::vector<std::string>& units,
                      bool utf16 = false) {
    const char* fields[] = {"name", "units", nullptr};
    size_t dims[2] = {1, 1};
    matvar_t* list = Mat_VarCreateStruct2("channel", 2, dims, fields);
    Mat_VarSetStructFieldByName(list, "name", 0, TextCells("name", names, utf16));
    Mat_VarSetStructFieldByName(list, "units", 0, TextCells("units", units, utf16));
    Write(list);
  }

 private:
  void Write(matvar_t* var) {
    ASSERT_NE(var, nullptr);
    EXPECT_EQ(Mat_VarWrite(mat_, var, compression_), 0);
    Mat_VarFree(var);
  }

  mat_t* mat_;
  matio_compression compression_;
};

// The three forms the TTC's files come in (and matio writes).
struct Form {
  const char* name;
  mat_ft version;
  bool compressed;
};
inline const Form kForms[] = {{"mat5", MAT_FT_MAT5, false}, {"mat7", MAT_FT_MAT5, true}, {"mat73", MAT_FT_MAT73, false}};

// Writes the bundled TTC run's columns, units and title as the TTC's .mat.
inline void WriteRigRunAsMat(const Dataset& run, const std::string& path, const Form& form) {
  MatWriter writer(path, form.version, form.compressed);
  std::vector<std::string> units;
  for (int j = 0; j < run.num_columns(); ++j) {
    writer.AddDoubles(run.column_names()[static_cast<size_t>(j)].c_str(), run.column(j));
    units.push_back(run.unit(j));
  }
  writer.AddText("tireid", "tirefit synthetic rig run");
  writer.AddChannelList(run.column_names(), units);
}

}  // namespace tirefit::testing

#endif  // TIREFIT_TESTS_MAT_WRITER_H_
