// CsvReader reads through a fixed buffer and parses numbers on the way: rows, lines, blanks,
// errors and the end of file must come out as for a file read whole, whatever the chunk
// boundaries.
#include "driftlab/io/csv_reader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "driftlab/core/input_error.h"

namespace driftlab::io {
namespace {

namespace fs = std::filesystem;

class CsvReaderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("driftlab_csv_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Write(const std::string& name, const std::string& text) {
    const std::string p = (dir_ / name).string();
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }
  static std::string ErrorOf(const std::string& path) {
    try {
      CsvReader r(path);
      while (r.Next())
        for (int c = 0; c < static_cast<int>(r.header().size()); ++c) r.Number(c);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

TEST_F(CsvReaderTest, BlanksCrLfByteOrderMarkAndCommentHeader) {
  CsvReader r(Write("a.csv", "\xEF\xBB\xBF# a, b ,c\r\n 1.5 ,2.25\t,\t-3e-2\r\n4,,6\r\n\r\n  \n"));
  ASSERT_EQ(r.header(), (std::vector<std::string>{"a", "b", "c"}));
  ASSERT_TRUE(r.Next());
  EXPECT_EQ(r.Number(0), 1.5);
  EXPECT_EQ(r.Number(1), 2.25);
  EXPECT_EQ(r.Number(2), -0.03);
  EXPECT_EQ(r.line(), 2);
  ASSERT_TRUE(r.Next());
  EXPECT_EQ(r.Number(0), 4.0);
  EXPECT_EQ(r.NumberOr(1, 7.5), 7.5);  // an empty field
  EXPECT_EQ(r.Number(2), 6.0);
  EXPECT_FALSE(r.Next());  // trailing blank lines end the data
  EXPECT_EQ(r.rows_read(), 2);
}

TEST_F(CsvReaderTest, FieldsThatAreNotWholeNumbersAreReportedWithTheirText) {
  const std::string h = "a,b\n";
  EXPECT_NE(ErrorOf(Write("e.csv", h + "1,1.5e\n"))
                .find(":2: column 'b': expected a number, got "
                      "'1.5e'"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Write("x.csv", h + "1.5x,2\n"))
                .find("column 'a': expected a number, got "
                      "'1.5x'"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Write("s.csv", h + "1 2,3\n")).find("got '1 2'"), std::string::npos);
  EXPECT_NE(ErrorOf(Write("n.csv", h + "1,-nan\n")).find("expected a finite number, got '-nan'"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Write("m.csv", h + "1,2,3\n")).find(":2: expected 2 fields"),
            std::string::npos);
}

// Several chunks of the reader's 1 MiB buffer: every row, in order, with its line number; a
// line longer than the buffer; the blank-line and NUL checks beyond the first chunk.
TEST_F(CsvReaderTest, LongFilesAndLongLinesAcrossTheBuffer) {
  std::string text = "t_s,v\n";
  const int n = 200000;  // about 2.7 MB
  for (int i = 0; i < n; ++i) text += std::to_string(i) + "," + std::to_string(i * 0.25) + "\n";
  const std::string p = Write("long.csv", text);
  {
    CsvReader r(p);
    double sum = 0.0;
    long rows = 0;
    while (r.Next()) {
      ASSERT_EQ(r.Number(0), static_cast<double>(rows)) << r.Where();
      ASSERT_EQ(r.line(), rows + 2);
      sum += r.Number(1);
      ++rows;
    }
    EXPECT_EQ(rows, n);
    EXPECT_EQ(sum, 0.25 * (n - 1.0) * n / 2.0);
    EXPECT_EQ(r.bytes_read(), text.size());
    EXPECT_GE(r.EstimatedRows(), static_cast<size_t>(n));
    EXPECT_LE(r.EstimatedRows(), static_cast<size_t>(1.2 * n));
  }
  // A bad row deep in the file names its line.
  std::string bad = text;
  bad.replace(bad.rfind("\n", bad.size() - 2) + 1, 1, "?");
  EXPECT_NE(ErrorOf(Write("bad.csv", bad))
                .find("bad.csv:" + std::to_string(n + 1) + ": column 't_s': expected a number"),
            std::string::npos);
  // A blank line inside the data, then data again two chunks later.
  std::string blank = "t_s,v\n1,2\n\n" + text.substr(6);
  EXPECT_NE(ErrorOf(Write("blank.csv", blank)).find("blank.csv:3: blank line inside the data"),
            std::string::npos);
  // A NUL byte after the first megabyte.
  std::string nul = text;
  nul[nul.size() - 10] = '\0';
  EXPECT_NE(ErrorOf(Write("nul.csv", nul)).find("binary data (NUL byte)"), std::string::npos);
  // One line (the header) longer than the buffer.
  std::string wide(1500000, 'x');
  CsvReader w(Write("wide.csv", "a," + wide + "\n1,2\n"));
  ASSERT_EQ(w.header().size(), 2u);
  EXPECT_EQ(w.header()[1].size(), wide.size());
  ASSERT_TRUE(w.Next());
  EXPECT_EQ(w.Number(1), 2.0);
  EXPECT_FALSE(w.Next());
}

}  // namespace
}  // namespace driftlab::io
