// MATLAB logs (imu.format: mat, gnss.format: mat): a flight written by the test itself as .mat
// files with matio (v5 and v7.3, a struct of columns and a labelled matrix) loads to exactly the
// samples of the same flight's CSV files; bad MAT input is reported by file, variable and row.
#include <gtest/gtest.h>
#include <matio.h>

#include <filesystem>
#include <fstream>

#include "cli_util.h"
#include "driftlab/core/input_error.h"
#include "driftlab/io/csv_reader.h"
#include "driftlab/io/flight_loader.h"
#include "driftlab/io/gnss_reader.h"
#include "driftlab/io/imu_reader.h"
#include "driftlab/io/simulation_files.h"
#include "driftlab/sim/simulator.h"
#include "test_util.h"

namespace driftlab::io {
namespace {

namespace fs = std::filesystem;

/// The columns of a CSV file as parsed numbers.
struct Table {
  std::vector<std::string> names;
  std::vector<std::vector<double>> cols;
};

Table ReadTable(const std::string& path) {
  CsvReader r(path);
  Table t;
  t.names = r.header();
  t.cols.resize(t.names.size());
  while (r.Next())
    for (size_t c = 0; c < t.names.size(); ++c) t.cols[c].push_back(r.Number(static_cast<int>(c)));
  return t;
}

matvar_t* Column(const std::vector<double>& v) {
  size_t dims[2] = {v.size(), 1};
  return Mat_VarCreate(nullptr, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, const_cast<double*>(v.data()),
                       0);
}

/// A 1x1 struct `name` with one field per column, fields named "<prefix><column name>".
void WriteStruct(mat_t* mat, const char* name, const Table& t, const std::string& prefix) {
  std::vector<std::string> fields;
  for (const std::string& n : t.names) fields.push_back(prefix + n);
  std::vector<const char*> fp;
  for (const std::string& f : fields) fp.push_back(f.c_str());
  size_t dims[2] = {1, 1};
  matvar_t* s = Mat_VarCreateStruct(name, 2, dims, fp.data(), static_cast<unsigned>(fp.size()));
  ASSERT_NE(s, nullptr);
  for (size_t c = 0; c < t.names.size(); ++c)
    Mat_VarSetStructFieldByName(s, fp[c], 0, Column(t.cols[c]));
  ASSERT_EQ(Mat_VarWrite(mat, s, MAT_COMPRESSION_ZLIB), 0);
  Mat_VarFree(s);
}

/// A numeric matrix `name` (rows x columns, column-major) and a cell array `labels` of names.
void WriteMatrix(mat_t* mat, const char* name, const std::vector<std::vector<double>>& cols,
                 const char* labels, const std::vector<std::string>& names) {
  const size_t n = cols.front().size();
  std::vector<double> data;
  for (const auto& c : cols) data.insert(data.end(), c.begin(), c.end());
  size_t dims[2] = {n, cols.size()};
  matvar_t* m = Mat_VarCreate(name, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, data.data(), 0);
  ASSERT_EQ(Mat_VarWrite(mat, m, MAT_COMPRESSION_NONE), 0);
  Mat_VarFree(m);
  size_t cdims[2] = {names.size(), 1};
  matvar_t* cell = Mat_VarCreate(labels, MAT_C_CELL, MAT_T_CELL, 2, cdims, nullptr, 0);
  for (size_t i = 0; i < names.size(); ++i) {
    size_t sdims[2] = {1, names[i].size()};
    Mat_VarSetCell(cell, static_cast<int>(i),
                   Mat_VarCreate(nullptr, MAT_C_CHAR, MAT_T_UTF8, 2, sdims,
                                 const_cast<char*>(names[i].data()), 0));
  }
  ASSERT_EQ(Mat_VarWrite(mat, cell, MAT_COMPRESSION_NONE), 0);
  Mat_VarFree(cell);
}

class MatReaderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("driftlab_mat_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    sim::Scenario sc = test::HeliScenario();
    sc.profile.segments.resize(2);
    sc.imu.rate_hz = 50;
    io::WriteSimulation(sim::Simulate(sc, {}), dir_.string());
    imu_ = ReadTable((dir_ / "imu.csv").string());
    gnss_ = ReadTable((dir_ / "gnss.csv").string());
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// flight.yaml of the simulation with its imu: and gnss: lines replaced.
  std::string Yaml(const std::string& imu, const std::string& gnss) {
    std::ifstream in(dir_ / "flight.yaml");
    std::string text, line;
    while (std::getline(in, line)) {
      if (line.rfind("imu:", 0) == 0)
        line = imu;
      else if (line.rfind("gnss:", 0) == 0)
        line = gnss;
      text += line + "\n";
    }
    const std::string p = (dir_ / "mat_flight.yaml").string();
    std::ofstream(p) << text;
    return p;
  }
  std::string Line(const char* key) {
    std::ifstream in(dir_ / "flight.yaml");
    std::string line;
    while (std::getline(in, line))
      if (line.rfind(key, 0) == 0) return line;
    return "";
  }
  /// The error of loading the flight with these imu: and gnss: lines ("" if it loads).
  std::string ErrorOf(const std::string& imu, const std::string& gnss) {
    try {
      LoadFlight(Yaml(imu, gnss));
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }

  /// The flight's IMU and GNSS in one file: a struct `log` of columns (IMU fields "imu_*") and
  /// a labelled matrix GPS whose time is in milliseconds, each fix held for two frames.
  std::string WriteMat(enum mat_ft version) {
    const std::string p = (dir_ / (version == MAT_FT_MAT73 ? "log73.mat" : "log5.mat")).string();
    mat_t* mat = Mat_CreateVer(p.c_str(), nullptr, version);
    EXPECT_NE(mat, nullptr);
    WriteStruct(mat, "log", imu_, "imu_");
    std::vector<std::vector<double>> cols(gnss_.names.size() + 1);
    std::vector<std::string> names = gnss_.names;
    names.push_back("fix");
    const size_t n = gnss_.cols[0].size();
    for (size_t i = 0; i < n; ++i)
      for (int frame = 0; frame < 2; ++frame) {
        for (size_t c = 0; c < gnss_.names.size(); ++c) {
          const double v = gnss_.cols[c][i];
          cols[c].push_back(c == 0 ? v * 1000.0 + frame * 10.0 : v);  // ms, frame time
        }
        cols.back().push_back(static_cast<double>(i));
      }
    WriteMatrix(mat, "GPS", cols, "GPS_label", names);
    Mat_Close(mat);
    return p;
  }
  /// The simulation's imu: line with the file and format replaced and a mat: key added.
  std::string MatLine(const char* key, const std::string& file_format, const std::string& file,
                      const std::string& mat) {
    std::string line = Line(key);
    const size_t at = line.find(file_format);
    EXPECT_NE(at, std::string::npos) << line;
    line.replace(at, file_format.size(), "file: " + file + ", format: mat");
    line.insert(line.rfind('}'), ", mat: " + mat);
    return line;
  }
  std::string ImuMatLine(const std::string& file) {
    return MatLine("imu:", "file: imu.csv, format: increments", file,
                   "{variable: log, columns: {t_s: imu_t_s, dtheta_x_rad: imu_dtheta_x_rad, "
                   "dtheta_y_rad: imu_dtheta_y_rad, dtheta_z_rad: imu_dtheta_z_rad, dvel_x_mps: "
                   "imu_dvel_x_mps, dvel_y_mps: imu_dvel_y_mps, dvel_z_mps: imu_dvel_z_mps}}");
  }
  std::string GnssMatLine(const std::string& file) {
    return MatLine("gnss:", "file: gnss.csv", file,
                   "{variable: GPS, labels: GPS_label, layout: canonical, columns: {t_s: t_s, "
                   "lat_deg: lat_deg, lon_deg: lon_deg, h_m: h_m, v_e_mps: v_e_mps, v_n_mps: "
                   "v_n_mps, v_u_mps: '7', sigma_v_mps: sigma_v_mps, sigma_pos_m: sigma_pos_m}, "
                   "scale: {t_s: 0.001}, sample_on_change: fix}");
  }

  fs::path dir_;
  Table imu_, gnss_;
};

void ExpectSameFlight(const Flight& csv, const Flight& mat) {
  ASSERT_EQ(csv.imu.size(), mat.imu.size());
  for (size_t i = 0; i < csv.imu.size(); ++i) {
    ASSERT_EQ(csv.imu[i].t_ns, mat.imu[i].t_ns) << i;
    ASSERT_EQ(csv.imu[i].dtheta_b, mat.imu[i].dtheta_b) << i;
    ASSERT_EQ(csv.imu[i].dvel_b, mat.imu[i].dvel_b) << i;
  }
  ASSERT_EQ(csv.gnss.size(), mat.gnss.size());
  for (size_t i = 0; i < csv.gnss.size(); ++i) {
    // Milliseconds times 0.001 may differ from the decimal seconds in the last bit.
    ASSERT_NEAR(csv.gnss[i].t_ns, mat.gnss[i].t_ns, 1) << i;
    ASSERT_EQ(csv.gnss[i].lat_rad, mat.gnss[i].lat_rad) << i;
    ASSERT_EQ(csv.gnss[i].v_n, mat.gnss[i].v_n) << i;
    ASSERT_EQ(csv.gnss[i].sigma_v_mps, mat.gnss[i].sigma_v_mps) << i;
  }
  EXPECT_EQ(csv.initial.t_ns, mat.initial.t_ns);
}

TEST_F(MatReaderTest, V5AndV73LogsLoadToTheSamplesOfTheCsvFiles) {
  const Flight csv = LoadFlight((dir_ / "flight.yaml").string());
  ASSERT_GT(csv.imu.size(), 1000u);
  ASSERT_GT(csv.gnss.size(), 10u);
  for (enum mat_ft v : {MAT_FT_MAT5, MAT_FT_MAT73}) {
    SCOPED_TRACE(v == MAT_FT_MAT5 ? "v5" : "v7.3");
    const std::string file = WriteMat(v);
    const Flight mat = LoadFlight(Yaml(ImuMatLine(file), GnssMatLine(file)));
    ExpectSameFlight(csv, mat);
    EXPECT_NE(std::find(mat.input_files.begin(), mat.input_files.end(), file),
              mat.input_files.end());
  }
}

TEST_F(MatReaderTest, SampleOnChangeKeepsOneRowPerFix) {
  GnssReadOptions o;
  o.format = "mat";
  o.mat.variable = "GPS";
  o.mat.labels = "GPS_label";
  o.mat.layout = "canonical";
  for (size_t c = 0; c < gnss_.names.size(); ++c)
    o.mat.columns.emplace_back(gnss_.names[c], std::to_string(c + 1));  // by column number
  o.mat.scale = {{"t_s", 0.001}};
  const std::string file = WriteMat(MAT_FT_MAT5);
  // Without it each fix counts twice (the frames are 10 ms apart)...
  EXPECT_EQ(ReadGnss(file, o).size(), 2 * gnss_.cols[0].size());
  // ...with it, once: at the frame where it first appears.
  o.mat.sample_on_change = "fix";
  const std::vector<GnssSample> g = ReadGnss(file, o);
  ASSERT_EQ(g.size(), gnss_.cols[0].size());
  EXPECT_NEAR(g[3].t_log_ns, SecondsToNs(gnss_.cols[0][3]), 1);
  EXPECT_EQ(g[3].h_m, gnss_.cols[3][3]);
}

TEST_F(MatReaderTest, BadMatInputNamesTheFileTheVariableAndTheRow) {
  const std::string file = WriteMat(MAT_FT_MAT5);
  const std::string gnss = GnssMatLine(file);
  // No such variable: the variables the file has are listed.
  std::string imu = ImuMatLine(file);
  imu.replace(imu.find("variable: log"), 13, "variable: IMU");
  std::string e = ErrorOf(imu, gnss);
  EXPECT_NE(e.find("no variable 'IMU' (the file has: 'log', 'GPS', 'GPS_label')"),
            std::string::npos)
      << e;
  // No such field: the struct's fields are listed.
  imu = ImuMatLine(file);
  imu.replace(imu.find("t_s: imu_t_s"), 12, "t_s: time");
  e = ErrorOf(imu, gnss);
  EXPECT_NE(e.find("column 't_s': variable 'log' has no field 'time' (its fields: 'imu_t_s', "
                   "'imu_dtheta_x_rad',"),
            std::string::npos)
      << e;
  // A missing layout column, as for a CSV header.
  imu = ImuMatLine(file);
  imu.replace(imu.find("t_s: imu_t_s, "), 14, "");
  e = ErrorOf(imu, gnss);
  EXPECT_NE(e.find("missing column 't_s'"), std::string::npos) << e;
  // A label that is not there.
  std::string g = gnss;
  g.replace(g.find("lat_deg: lat_deg"), 16, "lat_deg: Lat");
  e = ErrorOf(ImuMatLine(file), g);
  EXPECT_NE(e.find("no label 'Lat' in 'GPS_label'"), std::string::npos) << e;
  // mat: without format: mat, and format: mat without mat:.
  e = ErrorOf(Line("imu:").substr(0, Line("imu:").size() - 1) + ", mat: {variable: log}}", gnss);
  EXPECT_NE(e.find("imu.mat: applies to format: mat only"), std::string::npos) << e;
  std::string no_mat = Line("imu:");
  no_mat.replace(no_mat.find("imu.csv, format: increments"), 27, file + ", format: mat");
  e = ErrorOf(no_mat, gnss);
  EXPECT_NE(e.find("imu.mat: missing required key for format: mat"), std::string::npos) << e;
  // Not a MAT file at all.
  e = ErrorOf(ImuMatLine((dir_ / "imu.csv").string()), gnss);
  EXPECT_NE(e.find("not a MAT file that matio can read"), std::string::npos) << e;
}

TEST_F(MatReaderTest, ANonFiniteValueIsReportedAtItsRow) {
  Table bad = imu_;
  bad.cols[2][41] = std::nan("");
  const std::string p = (dir_ / "nan.mat").string();
  mat_t* mat = Mat_CreateVer(p.c_str(), nullptr, MAT_FT_MAT5);
  WriteStruct(mat, "log", bad, "imu_");
  Mat_Close(mat);
  ImuReadOptions o;
  o.format = "mat";
  o.mat.variable = "log";
  for (const std::string& n : imu_.names) o.mat.columns.emplace_back(n, "imu_" + n);
  try {
    ReadImu(p, o);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "nan.mat: variable 'log' row 42: column 'dtheta_y_rad': expected a finite "
                  "number, got nan"),
              std::string::npos)
        << e.what();
  }
}

// The bundled real logs came as .mat files: where the originals are on this machine, the
// configs that point at them load to the samples of the CSV extracts.
TEST(MatBundledLogs, TheOriginalThorLogGivesTheSamplesOfItsCsvExtract) {
  const std::string mat_yaml = test::SourcePath("configs/umn_thor_flight75_mat.yaml");
  const std::string mat_file = test::SourcePath("../shared/datasets/") +
                               "umn-thor-flight75/"
                               "thor_flight75_WaypointTracker_150squareWaypointNew_2012_10_10.mat";
  if (!fs::exists(mat_file)) GTEST_SKIP() << mat_file << " is not on this machine";
  // The CSV flight as logged (the .mat holds the same bias-compensated sensors; the CSV flight
  // restores the raw ones by default).
  test::TempDir dir("mat_thor_csv");
  std::string y = test::ReadFileText(test::SourcePath("configs/umn_thor_flight75.yaml"));
  for (size_t at = y.find("../datasets"); at != std::string::npos; at = y.find("../datasets"))
    y.replace(at, 11, test::SourcePath("datasets"));
  const size_t grade = y.find("grade: mems,");
  ASSERT_NE(grade, std::string::npos);
  y.replace(grade, 12, "grade: mems, restore_raw: false,");
  std::ofstream(dir / "thor.yaml") << y;
  const Flight csv = LoadFlight(dir / "thor.yaml");
  const Flight mat = LoadFlight(mat_yaml);
  ASSERT_EQ(csv.imu.size(), mat.imu.size());
  // The CSV prints the times to the millisecond; the MAT times are single-precision values
  // (steps of 15 us at 200 s, 61 us above 512 s), so an interval of 20 ms differs by up to 60 us:
  // the rate-integrated increments agree to that relative precision, the rates themselves exactly.
  double max_rel = 0.0;
  for (size_t i = 0; i < csv.imu.size(); ++i) {
    ASSERT_NEAR(csv.imu[i].t_ns, mat.imu[i].t_ns, 40000) << i;  // float32 above 512 s: 61 us steps
    const double dt_csv = DtSeconds(i ? csv.imu[i - 1].t_ns : csv.initial.t_ns, csv.imu[i].t_ns);
    const double dt_mat = DtSeconds(i ? mat.imu[i - 1].t_ns : mat.initial.t_ns, mat.imu[i].t_ns);
    // Rescaled to the CSV's interval, the MAT increment is the CSV's to 1e-7 (9 printed digits).
    const Vec3 d = mat.imu[i].dtheta_b * (dt_csv / dt_mat) - csv.imu[i].dtheta_b;
    max_rel = std::max(max_rel, d.norm() / (csv.imu[i].dtheta_b.norm() + 1e-9));
  }
  EXPECT_LT(max_rel, 1e-6);
  ASSERT_EQ(csv.gnss.size(), mat.gnss.size());
  for (size_t i = 0; i < csv.gnss.size(); ++i) {
    ASSERT_NEAR(csv.gnss[i].t_ns, mat.gnss[i].t_ns, 40000) << i;
    ASSERT_NEAR(csv.gnss[i].lat_rad, mat.gnss[i].lat_rad, 1e-9) << i;
    ASSERT_NEAR((csv.gnss[i].v_n - mat.gnss[i].v_n).norm(), 0.0, 1e-5) << i;
  }
}

TEST(MatBundledLogs, TheOriginalX8LogGivesTheImuSamplesOfItsCsvExtract) {
  const std::string mat_file =
      test::SourcePath("../shared/datasets/") + "inertialnav-x8-testlog2/TestLog2.mat";
  if (!fs::exists(mat_file)) GTEST_SKIP() << mat_file << " is not on this machine";
  const Flight csv = LoadFlight(test::SourcePath("configs/inertialnav_x8_testlog2.yaml"));
  const Flight mat = LoadFlight(test::SourcePath("configs/inertialnav_x8_testlog2_mat.yaml"));
  ASSERT_EQ(csv.imu.size(), mat.imu.size());
  for (size_t i = 0; i < csv.imu.size(); ++i) {
    ASSERT_EQ(csv.imu[i].t_ns, mat.imu[i].t_ns) << i;  // whole milliseconds: exact
    // TimeMS x 0.001 and the printed seconds may differ in the last bit (6e-14 s at 300 s),
    // an interval of 20 ms by 5e-12 of itself.
    ASSERT_LT((csv.imu[i].dtheta_b - mat.imu[i].dtheta_b).norm(),
              1e-10 * csv.imu[i].dtheta_b.norm() + 1e-18)
        << i;
    ASSERT_LT((csv.imu[i].dvel_b - mat.imu[i].dvel_b).norm(),
              1e-10 * csv.imu[i].dvel_b.norm() + 1e-18)
        << i;
  }
  EXPECT_EQ(csv.gnss.size(), mat.gnss.size());
}

}  // namespace
}  // namespace driftlab::io
