// The plate deck's output files read back: particle dumps every dump_dt of simulated time although
// the timestep changes when the particle breaks, particles.pvd listing them with their times, the
// named per-sphere fields in the binary .vtp files, and the time series' step and peak columns.
#include <gtest/gtest.h>

#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>
#include <vtkXMLPolyDataReader.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

constexpr double kDumpDt = 5e-5;  // s

struct Dataset {
  double time;
  std::string file;
};

// One short plate run (25.2 m/s, shape 5, seed 1: breaks at ~0.28 ms, the timestep drops), shared by
// the tests of a process, in a folder of the first test's name (ctest runs each test on its own).
const fs::path &plate_run() {
  static const fs::path out = [] {
    const fs::path dir = fs::path(CRUSH_OUTPUT_DIR) / testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::string command = std::string("cd ") + CRUSH_SOURCE_DIR + " && " + CRUSH_EXE +
                                " -in input/impact_plate/in.impact_plate -var preset full -var out " + dir.string() +
                                " -var tend 0.0006 -var dump_dt 5e-5 -var series_dt 1e-5 -log " +
                                (dir / "log.liggghts").string() + " > " + (dir / "screen.txt").string() + " 2>&1";
    EXPECT_EQ(std::system(command.c_str()), 0) << command;
    return dir;
  }();
  return out;
}

std::vector<Dataset> read_pvd(const fs::path &path) {
  vtkNew<vtkXMLDataParser> parser;
  parser->SetFileName(path.c_str());
  EXPECT_EQ(parser->Parse(), 1) << path;
  std::vector<Dataset> out;
  vtkXMLDataElement *root = parser->GetRootElement();
  if (!root) return out;
  EXPECT_STREQ(root->GetAttribute("type"), "Collection");
  vtkXMLDataElement *collection = root->FindNestedElementWithName("Collection");
  if (!collection) return out;
  for (int i = 0; i < collection->GetNumberOfNestedElements(); ++i) {
    vtkXMLDataElement *d = collection->GetNestedElement(i);
    out.push_back({std::stod(d->GetAttribute("timestep")), d->GetAttribute("file")});
  }
  return out;
}

long long step_of(const std::string &file) {
  const std::size_t underscore = file.rfind('_'), dot = file.rfind('.');
  return std::stoll(file.substr(underscore + 1, dot - underscore - 1));
}

// Rows of timeseries.txt as name -> values.
std::map<std::string, std::vector<double>> read_series(const fs::path &path) {
  std::ifstream in(path);
  std::vector<std::string> names;
  std::map<std::string, std::vector<double>> columns;
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    if (line[0] == '#') {
      std::string word;
      words >> word;
      names.clear();
      while (words >> word) names.push_back(word.substr(0, word.find('(')));
      continue;
    }
    double v;
    for (std::size_t i = 0; words >> v; ++i) columns[names.at(i)].push_back(v);
  }
  return columns;
}

TEST(OutputFiles, ParticleDumpsEveryDumpDtBeforeAndAfterTheTimestepChange) {
  const fs::path &out = plate_run();
  const std::vector<Dataset> dumps = read_pvd(out / "particles.pvd");
  ASSERT_EQ(dumps.size(), 13u);  // t = 0 (set-up) and 12 multiples of 50 µs up to 0.6 ms
  std::set<long long> gaps;
  for (std::size_t k = 0; k < dumps.size(); ++k) {
    EXPECT_TRUE(fs::exists(out / dumps[k].file)) << dumps[k].file;
    const double target = k * kDumpDt;
    EXPECT_GE(dumps[k].time, target - 1e-12) << k;
    EXPECT_LT(dumps[k].time - target, 2e-7) << k << ": more than a timestep late";  // dt <= 1.1e-7 s
    if (k > 1) gaps.insert(step_of(dumps[k].file) - step_of(dumps[k - 1].file));
  }
  // the same interval of time took different step counts: the timestep changed during the run
  ASSERT_GE(gaps.size(), 2u);
  EXPECT_GT(static_cast<double>(*gaps.rbegin()) / *gaps.begin(), 1.3);
}

TEST(OutputFiles, DumpsCarryTheNamedFieldsAndTheBodiesOfTheLedger) {
  const fs::path &out = plate_run();
  const std::vector<Dataset> dumps = read_pvd(out / "particles.pvd");
  ASSERT_FALSE(dumps.empty());
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName((out / dumps.back().file).c_str());
  reader->Update();
  vtkPolyData *data = reader->GetOutput();
  ASSERT_GT(data->GetNumberOfPoints(), 0);
  for (const char *name : {"id", "type", "v", "f", "omega", "radius", "mass", "body_id", "generation", "body_size",
                           "contact_energy", "normal_force"})
    EXPECT_NE(data->GetPointData()->GetArray(name), nullptr) << name;
  // the bodies of the last dump are the body rows of the ledger written at the same time
  std::set<long long> dumped;
  vtkDataArray *ids = data->GetPointData()->GetArray("body_id");
  for (vtkIdType i = 0; ids && i < ids->GetNumberOfTuples(); ++i) dumped.insert(std::llround(ids->GetTuple1(i)));
  std::set<long long> ledger;
  std::ifstream in(out / "ledger.csv");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("body,", 0) == 0) ledger.insert(std::stoll(line.substr(5, line.find(',', 5) - 5)));
  EXPECT_EQ(dumped, ledger);
  EXPECT_GT(ledger.size(), 1u) << "the particle should have broken";
}

TEST(OutputFiles, TimeSeriesRowsEverySeriesDtWithStepAndPeakForce) {
  const fs::path &out = plate_run();
  auto series = read_series(out / "timeseries.txt");
  for (const char *name : {"time", "step", "largest_normal_force", "peak_normal_force"})
    ASSERT_EQ(series.count(name), 1u) << name;
  const auto &time = series["time"], &step = series["step"];
  ASSERT_EQ(time.size(), 60u);  // 10 µs rows to 0.6 ms
  for (std::size_t k = 0; k < time.size(); ++k) {
    EXPECT_GE(time[k], 1e-5 * (k + 1) - 1e-12) << k;
    EXPECT_LT(time[k] - 1e-5 * (k + 1), 2e-7) << k;
    if (k) {
      EXPECT_GT(step[k], step[k - 1]);
    }
  }
  // the peak since the last row is never below the force of the row's own step, and sees impacts
  // between the sampled steps
  const auto &at_step = series["largest_normal_force"], &peak = series["peak_normal_force"];
  int above = 0;
  for (std::size_t k = 0; k < peak.size(); ++k) {
    EXPECT_GE(peak[k], at_step[k]) << k;
    if (peak[k] > at_step[k] * 1.01) ++above;
  }
  EXPECT_GT(above, 0);
  EXPECT_GT(*std::max_element(peak.begin(), peak.end()), *std::max_element(at_step.begin(), at_step.end()));
}

}  // namespace
