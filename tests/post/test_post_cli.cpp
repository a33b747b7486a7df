// Command-line tests of crush-post: every sub-command on synthetic run files written here, checking
// the JSON answers, valid PNG/SVG/VTP output, and that bad files give file:line errors, a non-zero
// exit status and no output.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <vtkCellData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>
#include <vtkXMLPolyDataReader.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <sys/wait.h>

namespace fs = std::filesystem;

namespace {

const std::string kHeader = "kind,id,parent,generation,mass,volume,d_eq,d_sieve,a,b,c,x,y,z,vx,vy,vz,qw,qx,qy,qz\n";

fs::path fresh_dir(const std::string &name) {
  const fs::path dir = fs::path(testing::TempDir()) / ("crush_post_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void write(const fs::path &path, const std::string &text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

std::string slurp(const fs::path &path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string row(const std::string &kind, int id, double grams, double d_eq_mm, double d_sieve_mm, double x = 0) {
  std::ostringstream r;
  r.precision(17);
  r << kind << "," << id << ",1,1," << 1e-3 * grams << ",1e-7," << 1e-3 * d_eq_mm << "," << 1e-3 * d_sieve_mm
    << ",0,0,0," << x << ",0,0,0,0,0,1,0,0,0\n";
  return r.str();
}

// The ledger of the README example: 10 g feed of 20 mm; bodies 1.5, 2.5, 3.5 and 15.5 mm (d_sieve
// 1, 2, 3, 12.5 mm) and 1 g of fines below 0.5 mm.
std::string example_ledger() {
  return "# crush-ledger v1 feed_mass=0.01 feed_size=0.02 seed=3 time=0.5 rpm=1300 V=0.92 C=25 e_dissipated=88.5\n" +
         kHeader + row("body", 2, 6, 15.5, 12.5) + row("body", 3, 1, 3.5, 3, 0.02) + row("body", 4, 1, 2.5, 2, 0.04) +
         row("body", 5, 1, 1.5, 1, 0.06) + row("fines", 1, 1, 0.5, 0.5);
}

struct Result {
  int status;
  std::string out, err;
};

Result crush_post(const std::string &args, const fs::path &dir) {
  const std::string out = (dir / "stdout.txt").string(), err = (dir / "stderr.txt").string();
  const int raw = std::system((std::string(CRUSH_POST_EXE) + " " + args + " > " + out + " 2> " + err).c_str());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(out), slurp(err)};
}

nlohmann::json read_json(const fs::path &path) { return nlohmann::json::parse(slurp(path)); }

void expect_png(const fs::path &path) {
  ASSERT_TRUE(fs::exists(path)) << path;
  const std::string bytes = slurp(path);
  ASSERT_GT(bytes.size(), 1000u) << path;
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << path;
}

void expect_svg(const fs::path &path) {
  ASSERT_TRUE(fs::exists(path)) << path;
  vtkNew<vtkXMLDataParser> parser;
  parser->SetFileName(path.c_str());
  ASSERT_EQ(parser->Parse(), 1) << path << " is not well-formed XML";
  ASSERT_NE(parser->GetRootElement(), nullptr);
  EXPECT_STREQ(parser->GetRootElement()->GetName(), "svg") << path;
}

TEST(PostProduct, JsonHasTheFixedKeysAndHandComputedValues) {
  const fs::path dir = fresh_dir("product");
  write(dir / "run" / "ledger.csv", example_ledger());
  const Result r = crush_post("product " + (dir / "run/ledger.csv").string() + " --json " + (dir / "p.json").string() +
                                  " --csv " + (dir / "bins.csv").string(),
                              dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("d_eq (volume-equivalent diameter)"), std::string::npos) << r.out;
  const nlohmann::json j = read_json(dir / "p.json");
  EXPECT_EQ(j["size_definition"], "d_eq");
  EXPECT_EQ(j["units"], "mm");
  EXPECT_DOUBLE_EQ(j["feed_mass_kg"].get<double>(), 0.01);
  EXPECT_EQ(j["count"], 4);
  EXPECT_NEAR(j["largest_mm"].get<double>(), 15.5, 1e-9);
  EXPECT_NEAR(j["mean_mm"].get<double>(), 23.0 / 4, 1e-9);
  EXPECT_NEAR(j["t10_percent"].get<double>(), 20.0 + 10.0 * std::log(2.0 / 1.5) / std::log(2.5 / 1.5), 1e-9);
  EXPECT_NEAR(j["eta"].get<double>(), 0.4, 1e-12);  // bins 0..3 of 1 mm; 15.5 mm is isolated
  EXPECT_EQ(j["eta_bin_mm"], 1.0);
  EXPECT_NEAR(j["fines_mass_kg"].get<double>(), 0.001, 1e-15);
  EXPECT_NEAR(j["e_dissipated_J_per_kg"].get<double>(), 88.5, 1e-12);
  const std::vector<double> want = {10, 10, 20, 20, 30, 40, 40, 40, 40, 100};
  ASSERT_EQ(j["passing"].size(), want.size());
  for (size_t i = 0; i < want.size(); ++i) EXPECT_NEAR(j["passing"][i]["percent"].get<double>(), want[i], 1e-9) << i;
  EXPECT_NEAR(j["passing"][3]["sieve_mm"].get<double>(), 2.36, 1e-12);
  const std::string csv = slurp(dir / "bins.csv");
  EXPECT_NE(csv.find("lower_mm,upper_mm,count,mass_kg"), std::string::npos);
  EXPECT_NE(csv.find("\n15,16,1,0.006,0,60,100\n"), std::string::npos) << csv;
}

TEST(PostProduct, SieveSizeBinAndSieveOptions) {
  const fs::path dir = fresh_dir("product_options");
  write(dir / "ledger.csv", example_ledger());
  const Result r = crush_post("product " + (dir / "ledger.csv").string() + " --size d_sieve --bin 2 --sieves 2.5,1 --out " +
                                  (dir / "out").string(),
                              dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = read_json(dir / "out/product.json");
  EXPECT_EQ(j["size_definition"], "d_sieve");
  EXPECT_NEAR(j["largest_mm"].get<double>(), 12.5, 1e-9);
  ASSERT_EQ(j["passing"].size(), 2u);
  EXPECT_NEAR(j["passing"][0]["sieve_mm"].get<double>(), 1.0, 1e-12);
  EXPECT_NEAR(j["passing"][0]["percent"].get<double>(), 20.0, 1e-9);  // fines 0.5 mm and the 1 mm body
  EXPECT_NEAR(j["passing"][1]["percent"].get<double>(), 30.0, 1e-9);
  EXPECT_NEAR(j["eta"].get<double>(), 0.4, 1e-12);  // 2 mm bins 0-1 hold 4 g, bin 6 holds 6 g
  EXPECT_EQ(j["eta_bin_mm"], 2.0);
  EXPECT_TRUE(fs::exists(dir / "out/bins.csv"));
  EXPECT_TRUE(fs::exists(dir / "out/sieves.csv"));
  EXPECT_NE(crush_post("product " + (dir / "ledger.csv").string() + " --size d_max", dir).status, 0);
  EXPECT_NE(crush_post("product " + (dir / "ledger.csv").string() + " --bin -1", dir).status, 0);
}

void expect_rejected(const std::string &name, const std::string &text, const std::string &where, const std::string &what) {
  const fs::path dir = fresh_dir("bad_" + name);
  const fs::path ledger = dir / "ledger.csv";
  write(ledger, text);
  const fs::path json = dir / "p.json";
  const Result r = crush_post("product " + ledger.string() + " --json " + json.string() + " --out " + (dir / "out").string(), dir);
  EXPECT_NE(r.status, 0) << name;
  EXPECT_NE(r.err.find(ledger.string() + ":" + where), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(what), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(json)) << name;
  EXPECT_FALSE(fs::exists(json.string() + ".tmp")) << name;
  EXPECT_FALSE(fs::exists(dir / "out/product.json")) << name;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST(PostProduct, BadLedgersGiveFileLineErrorsAndWriteNothing) {
  std::string text = example_ledger();
  expect_rejected("mass", text.replace(text.find("feed_mass=0.01"), 14, "feed_mass=0.011"), "1:", "add up to");
  text = example_ledger();
  expect_rejected("version", text.replace(text.find("v1"), 2, "v7"), "1:", "unknown ledger format version 'v7'");
  text = example_ledger();
  expect_rejected("row", text.replace(text.find("body,3,1,1,"), 11, "body,3,1,x,"), "4:", "generation = 'x'");
  text = example_ledger();
  expect_rejected("short", text + "body,9,1,1,0.001\n", "8:", "expected 21");
}

// A run whose eta is `eta` exactly: a 2-bin continuous run of eta·10 g and an isolated 15.5 mm body.
std::string ledger_with_eta(double eta, int seed, const std::string &parameters) {
  std::ostringstream header;
  header << "# crush-ledger v1 feed_mass=0.01 feed_size=0.02 seed=" << seed << " time=1 " << parameters << "\n";
  return header.str() + kHeader + row("body", 2, 5 * eta, 0.5, 0.5) + row("body", 3, 5 * eta, 1.5, 1.5) +
         row("body", 4, 10 * (1 - eta), 15.5, 15.5);
}

fs::path write_batch(const std::string &name) {
  const fs::path dir = fresh_dir(name);
  const double low[] = {0.4, 0.5, 0.6};
  for (int s = 0; s < 3; ++s)
    write(dir / "runs" / ("rpm1000_s" + std::to_string(s)) / "ledger.csv",
          ledger_with_eta(low[s], s + 1, "rpm=1000 V=0.92 C=25 e_dissipated=" + std::to_string(10 * (s + 1))));
  for (int s = 0; s < 2; ++s)
    write(dir / "runs" / ("rpm1500_s" + std::to_string(s)) / "ledger.csv",
          ledger_with_eta(0.75, s + 1, "rpm=1500 V=0.92 C=25"));
  return dir;
}

TEST(PostBatch, MeanAndStudentConfidenceIntervalPerParameterSet) {
  const fs::path dir = write_batch("batch");
  const Result r = crush_post("batch " + (dir / "runs").string() + " --out " + (dir / "out").string(), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("against rpm"), std::string::npos) << r.out;
  const nlohmann::json j = read_json(dir / "out/batch.json");
  ASSERT_EQ(j["groups"].size(), 2u);
  const nlohmann::json &low = j["groups"][j["against"]["rpm"][0].get<int>()];
  const nlohmann::json &high = j["groups"][j["against"]["rpm"][1].get<int>()];
  EXPECT_EQ(low["parameters"]["rpm"], "1000");
  EXPECT_EQ(low["runs"], 3);
  EXPECT_NEAR(low["measures"]["eta"]["mean"].get<double>(), 0.5, 1e-12);
  // sd 0.1, n 3: half-width t(0.975, 2) · 0.1 / √3 with t(0.975, 2) = 4.302652729911275.
  EXPECT_NEAR(low["measures"]["eta"]["ci95"].get<double>(), 4.302652729911275 * 0.1 / std::sqrt(3.0), 1e-9);
  EXPECT_NEAR(low["measures"]["e_dissipated_J_per_kg"]["mean"].get<double>(), 20.0, 1e-9);
  EXPECT_EQ(high["parameters"]["rpm"], "1500");
  EXPECT_NEAR(high["measures"]["eta"]["mean"].get<double>(), 0.75, 1e-12);
  EXPECT_NEAR(high["measures"]["eta"]["ci95"].get<double>(), 0.0, 1e-12);
  EXPECT_FALSE(high["measures"].contains("e_dissipated_J_per_kg"));
  EXPECT_TRUE(fs::exists(dir / "out/batch.csv"));
  EXPECT_TRUE(fs::exists(dir / "out/batch_rpm.csv"));
  EXPECT_TRUE(fs::exists(dir / "out/batch_V.csv"));

  write(dir / "runs/broken/ledger.csv", "# crush-ledger v2 feed_mass=1 feed_size=1 seed=1 time=0\n");
  const Result bad = crush_post("batch " + (dir / "runs").string() + " --json " + (dir / "bad.json").string(), dir);
  EXPECT_NE(bad.status, 0);
  EXPECT_NE(bad.err.find("broken/ledger.csv:1:"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(dir / "bad.json"));
}

// The rows of a CSV table whose first line is its header: column name → values.
std::map<std::string, std::vector<std::string>> csv_columns(const fs::path &path) {
  std::istringstream in(slurp(path));
  auto split = [](const std::string &line) {
    std::vector<std::string> f;
    std::stringstream s(line);
    for (std::string x; std::getline(s, x, ',');) f.push_back(x);
    if (!line.empty() && line.back() == ',') f.emplace_back();
    return f;
  };
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> names = split(line);
  std::map<std::string, std::vector<std::string>> columns;
  while (std::getline(in, line)) {
    const std::vector<std::string> f = split(line);
    EXPECT_EQ(f.size(), names.size()) << line;
    for (std::size_t i = 0; i < names.size() && i < f.size(); ++i) columns[names[i]].push_back(f[i]);
  }
  return columns;
}

// η rising with rpm (3 seeds per speed, every run above every run of a slower speed) for shape 5 and
// flat for shape 7: the trend of shape 5 is found (Jonckheere–Terpstra exact: every one of the
// 12!/(3!)^4 orderings but one is less extreme) and that of shape 7 is not; the neighbouring
// differences carry Welch intervals, whether read from the runs or from the batch table.
TEST(PostBatch, TrendsAgainstRotorSpeedFromRunsAndFromTheTable) {
  const fs::path dir = fresh_dir("batch_trends");
  const int rpm[] = {1000, 1100, 1300, 1500};
  const double flat[] = {0.31, 0.26, 0.36};
  for (int r = 0; r < 4; ++r)
    for (int s = 0; s < 3; ++s) {
      const std::string rpm_text = std::to_string(rpm[r]);
      write(dir / "runs" / ("rpm" + rpm_text + "_shape5_seed" + std::to_string(s)) / "ledger.csv",
            ledger_with_eta(0.2 + 0.15 * r + 0.05 * s, s + 1, "rpm=" + rpm_text + " shape=5 V=0.92 C=25"));
      write(dir / "runs" / ("rpm" + rpm_text + "_shape7_seed" + std::to_string(s)) / "ledger.csv",
            ledger_with_eta(flat[(s + r) % 3], s + 1, "rpm=" + rpm_text + " shape=7 V=0.92 C=10"));
    }
  const Result r = crush_post("batch " + (dir / "runs").string() + " --axes rpm --out " + (dir / "out").string(), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  auto t = csv_columns(dir / "out/trends_rpm.csv");
  std::size_t rise = t["series"].size(), still = t["series"].size();
  for (std::size_t i = 0; i < t["series"].size(); ++i) {
    if (t["measure"][i] != "eta") continue;
    if (t["series"][i] == "shape=5") rise = i;
    if (t["series"][i] == "shape=7") still = i;
  }
  ASSERT_LT(rise, t["series"].size());
  ASSERT_LT(still, t["series"].size());
  EXPECT_EQ(t["direction"][rise], "increases");
  EXPECT_EQ(t["test"][rise], "Jonckheere-Terpstra");
  EXPECT_EQ(t["jt_method"][rise], "exact");
  EXPECT_NEAR(std::stod(t["jt_p_increase"][rise]), 1.0 / 369600.0, 1e-9);
  EXPECT_EQ(t["direction"][still], "not resolved");
  EXPECT_GT(std::stod(t["p"][still]), 0.3);
  const nlohmann::json about = read_json(dir / "out/trends_rpm.json");
  EXPECT_EQ(about["table"], "trends_rpm.csv");
  EXPECT_NE(about["tests"]["trend"].get<std::string>().find("Jonckheere"), std::string::npos);
  const std::string words = slurp(dir / "out/trends.md");
  EXPECT_NE(words.find("η against rotor speed"), std::string::npos) << words;
  EXPECT_NE(words.find("increases for shape 5"), std::string::npos) << words;
  EXPECT_NE(words.find("not resolved with 3 seeds per case for shape 7 (p = 1"), std::string::npos) << words;

  // 1000 → 1100 rpm of shape 5: means 0.25 and 0.40, sd 0.05 each: Welch df 4, half-width
  // t(0.975, 4)·0.05·√(2/3).
  auto d = csv_columns(dir / "out/differences_rpm.csv");
  const double half = 2.776445105 * 0.05 * std::sqrt(2.0 / 3.0);
  bool found = false;
  for (std::size_t i = 0; i < d["series"].size(); ++i)
    if (d["series"][i] == "shape=5" && d["measure"][i] == "eta" && d["from"][i] == "1000") {
      found = true;
      EXPECT_NEAR(std::stod(d["difference"][i]), 0.15, 1e-9);
      EXPECT_NEAR(std::stod(d["ci95_low"][i]), 0.15 - half, 1e-5);
      EXPECT_NEAR(std::stod(d["ci95_high"][i]), 0.15 + half, 1e-5);
      EXPECT_EQ(d["resolved"][i], "yes");
    }
  EXPECT_TRUE(found);

  const Result again = crush_post("batch --table " + (dir / "out/batch.csv").string() + " --axes rpm --out " +
                                      (dir / "from_table").string(), dir);
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_EQ(csv_columns(dir / "from_table/differences_rpm.csv")["ci95_low"], d["ci95_low"]);
  t = csv_columns(dir / "from_table/trends_rpm.csv");
  EXPECT_EQ(t["test"][rise], "Welch straight line");
  EXPECT_EQ(t["direction"][rise], "increases");
  EXPECT_TRUE(t["jt_p"][rise].empty());
  EXPECT_FALSE(fs::exists(dir / "from_table/batch_classes.csv"));

  // The figure from the table: the mean as a line, its interval as a band, the trends in the title.
  const Result plot = crush_post("plot --batch --table " + (dir / "out/batch.csv").string() + " --axes rpm --out " +
                                     (dir / "figures").string(), dir);
  ASSERT_EQ(plot.status, 0) << plot.err;
  expect_png(dir / "figures/eta_vs_rpm.png");
  const std::string script = slurp(dir / "figures/eta_vs_rpm.gp");
  EXPECT_NE(script.find("using 1:3:4 with filledcurves"), std::string::npos) << script;
  EXPECT_NE(script.find("increases in 1 of 2 series"), std::string::npos) << script;
}

TEST(PostPlot, ProductAndBatchFiguresAreValidPngAndSvg) {
  const fs::path dir = write_batch("plot");
  write(dir / "one" / "ledger.csv", example_ledger());
  Result r = crush_post("plot " + (dir / "one/ledger.csv").string() + " --out " + (dir / "figures").string(), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char *name : {"number_histogram", "mass_distribution", "cumulative_passing", "eta_bins"}) {
    expect_png(dir / "figures" / (std::string(name) + ".png"));
    expect_svg(dir / "figures" / (std::string(name) + ".svg"));
    EXPECT_TRUE(fs::exists(dir / "figures" / (std::string(name) + ".dat")));
    EXPECT_FALSE(fs::exists(dir / "figures" / (std::string(name) + ".png.tmp")));
  }
  r = crush_post("plot --batch " + (dir / "runs").string() + " --out " + (dir / "batch").string(), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char *name : {"eta_vs_rpm", "t10_vs_rpm", "eta_vs_V", "eta_vs_C"}) {
    expect_png(dir / "batch" / (std::string(name) + ".png"));
    expect_svg(dir / "batch" / (std::string(name) + ".svg"));
  }
  EXPECT_NE(slurp(dir / "batch/eta_vs_rpm.dat").find("1000 0.5 "), std::string::npos);
}

// The blocks of a gnuplot data file (separated by two blank lines), each a list of rows of numbers.
std::vector<std::vector<std::vector<double>>> data_blocks(const fs::path &path) {
  std::vector<std::vector<std::vector<double>>> blocks(1);
  std::istringstream in(slurp(path));
  int blank = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) {
      if (++blank == 2 && !blocks.back().empty()) blocks.emplace_back();
      continue;
    }
    blank = 0;
    if (line[0] == '#') continue;
    std::istringstream words(line);
    std::vector<double> row;
    for (double v; words >> v;) row.push_back(v);
    blocks.back().push_back(row);
  }
  if (blocks.back().empty()) blocks.pop_back();
  return blocks;
}

// The value of the step function drawn by the vertices (x, y) at x = s: the last horizontal segment
// [x_i, x_(i+1)] with x_i <= s < x_(i+1).
double staircase_at(const std::vector<std::vector<double>> &vertices, double s) {
  double value = std::nan("");
  for (size_t i = 0; i + 1 < vertices.size(); ++i)
    if (vertices[i][1] == vertices[i + 1][1] && vertices[i][0] <= s && s < vertices[i + 1][0]) value = vertices[i][1];
  return value;
}

// The cumulative curve is the step function through every piece: at every sieve of the product
// table its value is the sieve's passing (the README ledger: 9.5 mm passes 40 %, a log interpolation
// between 3.5 and 15.5 mm would draw ~75 %).
TEST(PostPlot, CumulativeStaircasePassesThroughEverySieveValue) {
  const fs::path dir = fresh_dir("plot_staircase");
  write(dir / "ledger.csv", example_ledger());
  const Result r = crush_post("plot " + (dir / "ledger.csv").string() + " --out " + (dir / "figures").string() +
                                  " --sieves 0.85,1.18,1.7,2.36,3.35,4.75,6.7,9.5,13.2,19,1.5,0.5,0.3",
                              dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto blocks = data_blocks(dir / "figures/cumulative_passing.dat");
  ASSERT_GE(blocks.size(), 3u);
  const auto &sieves = blocks[0], &stairs = blocks[1];
  ASSERT_EQ(sieves.size(), 13u);
  for (const auto &sieve : sieves)
    EXPECT_NEAR(staircase_at(stairs, sieve[0]), sieve[1], 1e-6) << "sieve " << sieve[0] << " mm";
  EXPECT_NEAR(staircase_at(stairs, 9.5), 40.0, 1e-6);
  // every piece size is a rise of the staircase: 0.5 (fines), 1.5, 2.5, 3.5, 15.5 mm
  for (double x : {0.5, 1.5, 2.5, 3.5, 15.5}) {
    int rises = 0;
    for (size_t i = 0; i + 1 < stairs.size(); ++i)
      if (stairs[i][0] == x && stairs[i + 1][0] == x && stairs[i + 1][1] > stairs[i][1]) ++rises;
    EXPECT_EQ(rises, 1) << x;
  }
  EXPECT_NEAR(stairs.back()[1], 100.0, 1e-9);
  // t10 point at feed size / 10 = 2 mm, on the chord between 1.5 and 2.5 mm
  ASSERT_GE(blocks.size(), 4u);
  EXPECT_NEAR(blocks[2][0][0], 2.0, 1e-9);
  EXPECT_NEAR(blocks[3][0][0], 1.5, 1e-9);
  EXPECT_NEAR(blocks[3][1][0], 2.5, 1e-9);
  // the title names the scene, speed, shape, seed, t10 and eta, not the file
  const std::string script = slurp(dir / "figures/cumulative_passing.gp");
  EXPECT_NE(script.find("rotary impact, 1300 rpm, seed 3: t10 = 25.6 %, η = 0.4"), std::string::npos) << script;
  EXPECT_EQ(script.find("ledger.csv"), std::string::npos);
  // fines band below the largest fines row (0.5 mm)
  EXPECT_NE(script.find("to first 0.5, graph 1"), std::string::npos);
  // √2 classes: the mass per class adds up to 100 %, 60 % of it in (13.2, 19] mm
  double mass = 0.0, top = 0.0;
  const auto classes = data_blocks(dir / "figures/mass_distribution.dat")[0];
  for (const auto &c : classes) {
    EXPECT_NEAR(c[1] / c[0], std::sqrt(2.0), 0.03) << c[0];
    mass += c[3] + c[4];
    if (c[0] == 13.2) top = c[3];
  }
  EXPECT_NEAR(mass, 100.0, 1e-6);
  EXPECT_NEAR(top, 60.0, 1e-6);
  // four fragments: the histogram names them
  EXPECT_NE(slurp(dir / "figures/number_histogram.gp").find("4 fragments: 15.5, 3.5, 2.5, 1.5 mm; fines 10 % of the mass"),
            std::string::npos);
}

// Batch plots: intervals clipped to [0, 1] for eta, one series per varying parameter, named compactly.
TEST(PostPlot, BatchIntervalsClippedAndCompactSeries) {
  const fs::path dir = fresh_dir("plot_batch_clip");
  const double spread[] = {0.02, 0.5, 0.98};  // mean 0.5, sd 0.48: 0.5 ± 1.19
  for (int s = 0; s < 3; ++s)
    write(dir / "runs" / ("a" + std::to_string(s)) / "ledger.csv",
          ledger_with_eta(spread[s], s + 1, "rpm=1000 shape=5 H=1.07 V=0.92 C=25 particle=polyhedron"));
  for (int s = 0; s < 2; ++s)
    write(dir / "runs" / ("b" + std::to_string(s)) / "ledger.csv",
          ledger_with_eta(0.3, s + 1, "rpm=1000 shape=7 H=1.07 V=0.92 C=10 particle=polyhedron"));
  const Result r = crush_post("plot --batch " + (dir / "runs").string() + " --out " + (dir / "batch").string(), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rpm = data_blocks(dir / "batch/eta_vs_rpm.dat");
  ASSERT_EQ(rpm.size(), 2u);  // shape 5 and shape 7
  for (const auto &block : rpm)
    for (const auto &row : block) {
      EXPECT_GE(row[2], 0.0);
      EXPECT_LE(row[3], 1.0);
    }
  const std::string script = slurp(dir / "batch/eta_vs_rpm.gp");
  EXPECT_NE(script.find("title \"shape=5\""), std::string::npos) << script;
  EXPECT_EQ(script.find("particle="), std::string::npos) << script;
  // against C the shapes are the points of one series (V = 0.92 for both)
  EXPECT_EQ(data_blocks(dir / "batch/eta_vs_C.dat").size(), 1u);
  expect_png(dir / "batch/eta_vs_C.png");
  expect_svg(dir / "batch/eta_vs_C.svg");
}

// The energy budget over time from a deck's timeseries.txt (columns by name, in any order).
TEST(PostPlot, EnergyBudgetFigureFromTheTimeSeries) {
  const fs::path dir = fresh_dir("plot_energy");
  const std::string header =
      "# time(s) bodies e_kinetic(J/kg) e_potential(J/kg) e_elastic(J/kg) e_hysteresis(J/kg) "
      "e_friction(J/kg) e_created(J/kg) e_lost(J/kg) e_fracture(J/kg) e_fines(J/kg) e_walls(J/kg) "
      "e_input(J/kg) e_accounted(J/kg) energy_residual\n";
  write(dir / "timeseries.txt", header + "0 1 300 0 0 0 0 0 0 0 0 0 300 300 0\n"
                                          "1e-4 1 150 0 10 130 5 0 0 0 0 0 300 295 0.0167\n"
                                          "2e-4 2 30 0 0 250 10 1 6 5 5 0 300 300 1e-6\n");
  Result r = crush_post("plot --energy " + (dir / "timeseries.txt").string() + " --out " + (dir / "figures").string(), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  expect_png(dir / "figures/energy_budget.png");
  expect_svg(dir / "figures/energy_budget.svg");
  // time in ms, then the residual and the terms, input first
  EXPECT_NE(slurp(dir / "figures/energy_budget.dat").find("\n0.2 1e-06 300 30 0 0 250 10 5 5 0\n"), std::string::npos)
      << slurp(dir / "figures/energy_budget.dat");

  write(dir / "old.txt", "# time(s) bodies e_mech(J/kg)\n0 1 300\n");
  r = crush_post("plot --energy " + (dir / "old.txt").string() + " --out " + (dir / "old").string(), dir);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("no column energy_residual"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "old"));
}

// crush-post series on a run folder: forces (thinning keeps the peak), energies, bodies and events,
// rotor power from the work of the walls, and the loading cycles' energy spectrum.
TEST(PostSeries, TimeFiguresFromTheTimeSeriesAndTheEventLog) {
  const fs::path dir = fresh_dir("series");
  std::string text =
      "# time(s) step bodies contact_force(N,sum_over_spheres) largest_normal_force(N) peak_normal_force(N) "
      "breakage_events e_kinetic(J/kg) e_potential(J/kg) e_elastic(J/kg) e_hysteresis(J/kg) e_friction(J/kg) "
      "e_created(J/kg) e_lost(J/kg) e_fracture(J/kg) e_fines(J/kg) e_walls(J/kg) e_input(J/kg) e_accounted(J/kg) "
      "energy_residual\n";
  // 10000 rows 1e-5 s apart (0.1 s): the walls work at 1000 W/kg for the first 0.05 s, then stop;
  // one peak of 5000 N at row 4321 that no sampled step saw.
  for (int i = 0; i < 10000; ++i) {
    const double t = 1e-5 * i, walls = 1000.0 * std::min(t, 0.05);
    std::ostringstream row;
    row.precision(12);
    row << t << " " << 100 * i << " " << (i < 6000 ? 1 : 5) << " 10 10 " << (i == 4321 ? 5000 : 20) << " "
        << (i < 6000 ? 0 : 1) << " " << walls << " 0 0 0 0 0 0 0 0 " << walls << " " << walls << " " << walls << " 0\n";
    text += row.str();
  }
  write(dir / "run/timeseries.txt", text);
  write(dir / "run/events.csv",
        "# crush-events v1\ntime,step,kind,id,generation,size,e_c,energy_before,energy_after,damage,t10,fragments,fines_mass\n"
        "0.01,1000,damage,1,0,0.02,2,200,199,0.005,0,0,0\n"
        "0.02,2000,damage,1,0,0.02,30,199,150,0.2,0,0,0\n"
        "0.06,6000,breakage,1,0,0.02,160,150,0,0,3,4,0.0001\n");
  const Result r = crush_post("series " + (dir / "run").string() + " --out " + (dir / "figures").string() + " --window 10", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char *name : {"contact_force", "energy_budget", "bodies", "rotor_power", "cycle_energy"}) {
    expect_png(dir / "figures" / (std::string(name) + ".png"));
    expect_svg(dir / "figures" / (std::string(name) + ".svg"));
  }
  // at most ~4000 rows plotted, the 5000 N peak kept
  const auto force = data_blocks(dir / "figures/contact_force.dat")[0];
  EXPECT_LE(force.size(), 4000u);
  double peak = 0.0;
  for (const auto &row : force) peak = std::max(peak, row[1]);
  EXPECT_EQ(peak, 5000.0);
  // power 1000 W/kg while the walls work, 0 after; work 50 J/kg = 50/3600 kWh/t
  const auto power = data_blocks(dir / "figures/rotor_power.dat")[0];
  ASSERT_GE(power.size(), 9u);
  EXPECT_NEAR(power[1][2], 1000.0, 1e-6);
  EXPECT_NEAR(power.back()[2], 0.0, 1e-9);
  EXPECT_NEAR(power.back()[3], 50.0 / 3600.0, 1e-9);
  // the cycles: 2 and 30 J/kg damage, 160 J/kg breakage, in classes of 10^(1/5)
  const auto cycles = data_blocks(dir / "figures/cycle_energy.dat")[0];
  int damage = 0, breakage = 0;
  for (const auto &c : cycles) {
    EXPECT_NEAR(c[1] / c[0], std::pow(10.0, 0.2), 1e-7);
    damage += static_cast<int>(c[3]);
    breakage += static_cast<int>(c[4]);
    if (c[3] + c[4] > 0) {
      EXPECT_TRUE((c[0] <= 2 && 2 < c[1]) || (c[0] <= 30 && 30 < c[1]) || (c[0] <= 160 && 160 < c[1]));
    }
  }
  EXPECT_EQ(damage, 2);
  EXPECT_EQ(breakage, 1);
  // the event log's breakages against time
  const auto events = data_blocks(dir / "figures/bodies.dat");
  ASSERT_EQ(events.size(), 2u);
  ASSERT_EQ(events[1].size(), 5u);  // from 0 at the first row, the three events, to the last row
  EXPECT_EQ(events[1].front()[1], 0.0);
  EXPECT_EQ(events[1][3][0], 60.0);  // the breakage at 0.06 s, in ms
  EXPECT_EQ(events[1][3][1], 1.0);
  EXPECT_NEAR(events[1].back()[0], 99.99, 1e-9);
  EXPECT_EQ(events[1].back()[1], 1.0);
  EXPECT_EQ(events[1].back()[2], 2.0);

  // a time series without the budget columns: named
  write(dir / "old/timeseries.txt", "# time(s) bodies contact_force(N)\n0 1 0\n1e-5 1 2\n");
  const Result bad = crush_post("series " + (dir / "old").string() + " --out " + (dir / "old_figures").string(), dir);
  EXPECT_NE(bad.status, 0);
  EXPECT_NE(bad.err.find("no column energy_residual"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(dir / "old_figures"));
}

// The numbers of a CSV table by column (comment lines '#' skipped, the column row first).
std::map<std::string, std::vector<double>> numeric_columns(const fs::path &path) {
  std::istringstream in(slurp(path));
  std::vector<std::string> names;
  std::map<std::string, std::vector<double>> columns;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> fields;
    std::istringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) fields.push_back(cell);
    if (names.empty()) {
      names = fields;
      continue;
    }
    for (size_t i = 0; i < fields.size() && i < names.size(); ++i) {
      char *end = nullptr;
      const double v = std::strtod(fields[i].c_str(), &end);
      columns[names[i]].push_back(*end == '\0' ? v : std::nan(""));
    }
  }
  return columns;
}

// An events.csv v3 row: a cycle of body `id` beginning at onset_time with speed and angle, its
// contact point at radius r in the x-y plane, with a wall or a body.
std::string onset_row(const std::string &kind, double time, int id, int cycle, double onset_time, double speed,
                      double angle, double r, bool wall) {
  std::ostringstream row;
  row << time << ",1," << kind << "," << id << ",0,0.02,100,200," << (kind == "damage" ? 150 : 0) << ","
      << (kind == "damage" ? 0.1 : 0) << "," << (kind == "damage" ? 0 : 20) << ",0,0,100,5,0,1,0," << cycle << ","
      << onset_time << "," << speed << "," << angle << "," << r << ",0,0.01," << (wall ? 1 : 0) << "\n";
  return row.str();
}

// First impact beyond the header's impact_radius and cycles before breakage, per run and per
// parameter set: the pipe contacts inside the radius and the body contact are passed over.
TEST(PostBatch, FirstImpactBeyondTheRadiusAndCyclesBeforeBreakage) {
  const fs::path dir = fresh_dir("batch_impact");
  const std::string events_head =
      "# crush-events v3\ntime,step,kind,id,generation,size,e_c,energy_before,energy_after,damage,t10,fragments,"
      "fines_mass,e_loaded,e_jump,e_inherited,wall_contacts,body_contacts,cycle,onset_time,onset_speed,onset_angle,"
      "onset_x,onset_y,onset_z,onset_wall\n";
  const double speed[] = {30.0, 34.0};
  for (int s = 0; s < 2; ++s) {
    const fs::path run = dir / "runs" / ("s" + std::to_string(s));
    write(run / "ledger.csv", ledger_with_eta(0.5, s + 1, "rpm=1000 V=0.92 C=25 impact_radius=0.2"));
    // Cycles 1-2 in the pipe (r < 0.2 m), 3 a body contact beyond it, 4 the anvil (it breaks).
    write(run / "events.csv", events_head + onset_row("damage", 0.01, 1, 1, 0.005, 5.0, 80.0, 0.05, true) +
                                  onset_row("damage", 0.02, 1, 2, 0.015, 20.0, 70.0, 0.18, true) +
                                  onset_row("damage", 0.03, 1, 3, 0.025, 29.0, 10.0, 0.40, false) +
                                  onset_row("breakage", 0.041, 1, 4, 0.04, speed[s], 10.0 * (s + 1), 0.59, true));
  }
  const Result r = crush_post("batch " + (dir / "runs").string() + " --json " + (dir / "b.json").string(), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json g = read_json(dir / "b.json")["groups"][0];
  EXPECT_FALSE(g["parameters"].contains("impact_radius"));  // a setting of the measure, not of the run
  EXPECT_NEAR(g["measures"]["impact_speed_m_s"]["mean"].get<double>(), 32.0, 1e-12);
  EXPECT_NEAR(g["measures"]["impact_angle_deg"]["mean"].get<double>(), 15.0, 1e-12);
  EXPECT_NEAR(g["measures"]["cycles_before_breakage"]["mean"].get<double>(), 3.0, 1e-12);
  EXPECT_NEAR(g["measures"]["cycles_before_breakage"]["sd"].get<double>(), 0.0, 1e-12);
  // --impact-radius instead of the header's: from 0.1 m the pipe's second cycle (20 m/s) is the first.
  const Result inner = crush_post("batch " + (dir / "runs").string() + " --impact-radius 0.1 --json " +
                                      (dir / "inner.json").string(), dir);
  ASSERT_EQ(inner.status, 0) << inner.err;
  EXPECT_NEAR(read_json(dir / "inner.json")["groups"][0]["measures"]["impact_speed_m_s"]["mean"].get<double>(), 20.0, 1e-12);
  const Result one = crush_post("product " + (dir / "runs/s0/ledger.csv").string(), dir);
  ASSERT_EQ(one.status, 0) << one.err;
  EXPECT_NE(one.out.find("first wall impact beyond impact_radius: 30 m/s at 10 deg to the normal (t 0.04 s, generation 0)"),
            std::string::npos) << one.out;
  EXPECT_NE(one.out.find("loading cycles of the first broken body before the one that broke it: 3"), std::string::npos)
      << one.out;
  // The figures against rpm draw the same means, and none for a log without onsets.
  const Result plot = crush_post("plot --batch " + (dir / "runs").string() + " --out " + (dir / "figures").string(), dir);
  ASSERT_EQ(plot.status, 0) << plot.err;
  for (const auto &[stem, mean] : {std::pair<std::string, double>{"impact_speed", 32.0}, {"impact_angle", 15.0}, {"cycles", 3.0}}) {
    const auto blocks = data_blocks(dir / "figures" / (stem + "_vs_rpm.dat"));
    ASSERT_EQ(blocks.size(), 1u) << stem;
    ASSERT_EQ(blocks[0].size(), 1u) << stem;
    EXPECT_NEAR(blocks[0][0][1], mean, 1e-9) << stem;
  }
  fs::remove(dir / "runs/s1/events.csv");
  std::ofstream(dir / "runs/s0/events.csv") << "# crush-events v2\ntime,step,kind,id,generation,size,e_c,energy_before,"
                                               "energy_after,damage,t10,fragments,fines_mass,e_loaded,e_jump,e_inherited,"
                                               "wall_contacts,body_contacts\n";
  const Result older = crush_post("plot --batch " + (dir / "runs").string() + " --out " + (dir / "older").string(), dir);
  ASSERT_EQ(older.status, 0) << older.err;
  EXPECT_TRUE(fs::exists(dir / "older/eta_vs_rpm.dat"));
  EXPECT_FALSE(fs::exists(dir / "older/impact_speed_vs_rpm.dat"));
}

// Every figure of `plot` and `plot --batch` draws what the tables of `product` and `batch` say:
// the sieve points are sieves.csv, the η bins are bins.csv (and the marked run holds η of
// product.json), the √2 classes hold the product's mass and fragment count, the fines band ends at
// the header's min_size (ledger v2), and the batch means are batch_<axis>.csv's.
TEST(PostFigures, ProductAndBatchDataFilesAgreeWithTheirTables) {
  const fs::path dir = fresh_dir("figures_tables");
  // v2: min_size 1 mm in the header, while the largest fines row is 0.5 mm
  std::string ledger = example_ledger();
  ledger.replace(0, ledger.find('\n'),
                 "# crush-ledger v2 feed_mass=0.01 feed_size=0.02 seed=3 time=0.5 min_size=0.001 rpm=1300 V=0.92 C=25");
  write(dir / "run/ledger.csv", ledger);
  Result r = crush_post("product " + (dir / "run/ledger.csv").string() + " --out " + (dir / "tables").string(), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  r = crush_post("plot " + (dir / "run/ledger.csv").string() + " --out " + (dir / "figures").string(), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json product = read_json(dir / "tables/product.json");
  const auto sieves = numeric_columns(dir / "tables/sieves.csv");
  const auto drawn_sieves = data_blocks(dir / "figures/cumulative_passing.dat")[0];
  ASSERT_EQ(drawn_sieves.size(), sieves.at("sieve_mm").size());
  for (size_t i = 0; i < drawn_sieves.size(); ++i) {
    EXPECT_NEAR(drawn_sieves[i][0], sieves.at("sieve_mm")[i], 1e-9);
    EXPECT_NEAR(drawn_sieves[i][1], sieves.at("passing_percent")[i], 1e-6);
  }
  EXPECT_NE(slurp(dir / "figures/cumulative_passing.gp").find("to first 1, graph 1"), std::string::npos)
      << "the fines band must end at min_size = 1 mm";
  const auto bins = numeric_columns(dir / "tables/bins.csv");
  const auto drawn_bins = data_blocks(dir / "figures/eta_bins.dat")[0];
  ASSERT_EQ(drawn_bins.size(), bins.at("lower_mm").size());
  double in_run = 0.0;
  for (size_t i = 0; i < drawn_bins.size(); ++i) {
    EXPECT_NEAR(drawn_bins[i][0], bins.at("lower_mm")[i], 1e-9);
    EXPECT_NEAR(drawn_bins[i][3], bins.at("mass_percent")[i], 1e-6);
    if (drawn_bins[i][4] == 1.0) in_run += drawn_bins[i][3];
  }
  EXPECT_NEAR(in_run / 100.0, product["eta"].get<double>(), 1e-6);
  double body_mass = 0.0, fines_mass = 0.0;
  int fragments = 0;
  const auto classes = data_blocks(dir / "figures/mass_distribution.dat")[0];
  for (const auto &c : classes) {
    body_mass += c[3];
    fines_mass += c[4];
    fragments += static_cast<int>(c[5]);
  }
  EXPECT_NEAR(fines_mass, 100.0 * product["fines_mass_kg"].get<double>() / product["feed_mass_kg"].get<double>(), 1e-6);
  EXPECT_NEAR(body_mass + fines_mass, 100.0, 1e-6);
  EXPECT_EQ(fragments, product["count"].get<int>());
  int counted = 0;
  const auto histogram = data_blocks(dir / "figures/number_histogram.dat")[0];
  for (const auto &c : histogram) counted += static_cast<int>(c[5]);
  EXPECT_EQ(counted, product["count"].get<int>());
  // the keys sit below the plots, off the data
  for (const char *name : {"cumulative_passing", "mass_distribution", "eta_bins"})
    EXPECT_NE(slurp(dir / "figures" / (std::string(name) + ".gp")).find("set key below"), std::string::npos) << name;

  const fs::path batch = write_batch("figures_tables_batch");
  r = crush_post("batch " + (batch / "runs").string() + " --out " + (batch / "tables").string(), batch);
  ASSERT_EQ(r.status, 0) << r.err;
  r = crush_post("plot --batch " + (batch / "runs").string() + " --out " + (batch / "figures").string(), batch);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto table = numeric_columns(batch / "tables/batch_rpm.csv");
  ASSERT_TRUE(table.count("rpm") && table.count("eta_mean")) << slurp(batch / "tables/batch_rpm.csv");
  std::map<double, double> drawn;  // rpm -> mean eta, over every series
  const auto series = data_blocks(batch / "figures/eta_vs_rpm.dat");
  for (const auto &block : series)
    for (const auto &row : block) drawn[row[0]] = row[1];
  ASSERT_EQ(drawn.size(), table.at("rpm").size());
  for (size_t i = 0; i < table.at("rpm").size(); ++i)
    EXPECT_NEAR(drawn.at(table.at("rpm")[i]), table.at("eta_mean")[i], 1e-6) << table.at("rpm")[i];
}

// Every figure of `series` draws what timeseries.txt and events.csv say: the bodies simulated and
// retired at the end are the last row's, the breakage and damage counts the event log's, each force
// curve's largest value the column's, the budget's last row the series' last row, the work of the
// walls its e_walls; forces that span decades go on a log axis; titles name the scene of the run's
// ledger, not its folder.
TEST(PostFigures, SeriesDataFilesAgreeWithTheTimeSeriesAndTheEventLog) {
  const fs::path dir = fresh_dir("figures_series");
  std::string text =
      "# time(s) step(-) bodies(-) contact_force(N,sum_over_spheres) largest_normal_force(N) peak_normal_force(N) "
      "breakage_events(-) e_kinetic(J/kg) e_potential(J/kg) e_elastic(J/kg) e_hysteresis(J/kg) e_friction(J/kg) "
      "e_created(J/kg) e_lost(J/kg) e_fracture(J/kg) e_fines(J/kg) e_walls(J/kg) e_input(J/kg) e_accounted(J/kg) "
      "energy_residual(-) bodies_simulated(-) bodies_retired(-)\n";
  // 200 rows: 1 body, then 9 after a breakage at row 100, 6 of them retired by the end; forces
  // from 0.01 N to 3000 N
  for (int i = 0; i < 200; ++i) {
    const int retired = i < 150 ? 0 : 6, bodies = i < 100 ? 1 : 9;
    std::ostringstream row;
    row.precision(10);
    row << 1e-4 * i << " " << 10 * i << " " << bodies << " " << (i == 120 ? 2500 : 0.01 * (1 + i % 7)) << " "
        << (i == 120 ? 2000 : 0.02) << " " << (i == 120 ? 3000 : 0.03) << " " << (i < 100 ? 0 : 1) << " "
        << 300 - i << " 0 0 " << i << " 0 0 0 0 0 " << 0.5 * i << " " << 300 + 0.5 * i << " " << 300 + 0.5 * i
        << " 0 " << bodies - retired << " " << retired << "\n";
    text += row.str();
  }
  write(dir / "folder_name/timeseries.txt", text);
  write(dir / "folder_name/events.csv",
        "# crush-events v1\ntime,step,kind,id,generation,size,e_c,energy_before,energy_after,damage,t10,fragments,fines_mass\n"
        "0.005,500,damage,1,0,0.02,20,200,190,0.05,0,0,0\n"
        "0.01,1000,breakage,1,0,0.02,200,190,0,0,3,8,0\n"
        "0.011,1100,damage,2,1,0.01,30,300,280,0.06,0,0,0\n");
  write(dir / "folder_name/ledger.csv",
        "# crush-ledger v2 feed_mass=0.01 feed_size=0.02 seed=4 time=0.02 min_size=0.0015 speed=25.2 deck=impact_plate shape=5\n" +
            kHeader + row("body", 2, 10, 19, 17));
  const Result r = crush_post("series " + (dir / "folder_name").string() + " --out " + (dir / "figures").string(), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto bodies = data_blocks(dir / "figures/bodies.dat");
  ASSERT_EQ(bodies.size(), 2u);
  EXPECT_EQ(bodies[0].back()[1], 3.0);  // simulated at the end: 9 - 6
  EXPECT_EQ(bodies[0].back()[2], 6.0);  // retired
  EXPECT_EQ(bodies[1].back()[1], 1.0);  // breakage events of events.csv
  EXPECT_EQ(bodies[1].back()[2], 2.0);  // damage events
  const std::string bodies_gp = slurp(dir / "figures/bodies.gp");
  EXPECT_NE(bodies_gp.find("simulated: 3 at the end"), std::string::npos) << bodies_gp;
  EXPECT_NE(bodies_gp.find("retired or lost: 6 at the end"), std::string::npos) << bodies_gp;
  EXPECT_NE(bodies_gp.find("set ylabel 'breakage events'"), std::string::npos) << "breakage on its own axis";
  const auto force = data_blocks(dir / "figures/contact_force.dat")[0];
  double peak = 0.0, largest = 0.0, sum = 0.0;
  for (const auto &row : force) {
    peak = std::max(peak, row[1]);
    largest = std::max(largest, row[2]);
    sum = std::max(sum, row[3]);
  }
  EXPECT_EQ(peak, 3000.0);
  EXPECT_EQ(largest, 2000.0);
  EXPECT_EQ(sum, 2500.0);
  const std::string force_gp = slurp(dir / "figures/contact_force.gp");
  EXPECT_NE(force_gp.find("set logscale y"), std::string::npos) << "forces over 5 decades: a log axis";
  for (const char *colour : {"#c0392b", "#1f5fa8", "#27ae60"}) EXPECT_NE(force_gp.find(colour), std::string::npos);
  const auto budget = data_blocks(dir / "figures/energy_budget.dat")[0];
  EXPECT_NEAR(budget.back()[0], 19.9, 1e-9);          // ms
  EXPECT_NEAR(budget.back()[2], 300 + 0.5 * 199, 1e-9);  // e_input
  EXPECT_NEAR(budget.back()[3], 300 - 199, 1e-9);        // e_kinetic
  const auto power = data_blocks(dir / "figures/rotor_power.dat")[0];
  EXPECT_NEAR(power.back()[3], 0.5 * 199 / 3600.0, 1e-9);
  int damage = 0, breakage = 0;
  const auto cycles = data_blocks(dir / "figures/cycle_energy.dat")[0];
  for (const auto &c : cycles) {
    damage += static_cast<int>(c[3]);
    breakage += static_cast<int>(c[4]);
  }
  EXPECT_EQ(damage, 2);
  EXPECT_EQ(breakage, 1);
  for (const char *name : {"contact_force", "energy_budget", "bodies", "rotor_power", "cycle_energy"}) {
    const std::string script = slurp(dir / "figures" / (std::string(name) + ".gp"));
    EXPECT_NE(script.find("impact plate, 25.2 m/s, shape 5, seed 4"), std::string::npos) << name;
    EXPECT_EQ(script.find("folder_name"), std::string::npos) << name;
  }
}

// crush-post's CSV tables open anywhere (csv readers, pandas, spreadsheets): the column row is the
// first line, and what the table was computed from is in the JSON file beside it.
TEST(PostTables, ColumnRowFirstAndTheMetadataBeside) {
  const fs::path dir = write_batch("tables_first_line");
  write(dir / "one/ledger.csv", example_ledger());
  Result r = crush_post("product " + (dir / "one/ledger.csv").string() + " --out " + (dir / "product").string() +
                            " --csv " + (dir / "own_bins.csv").string(),
                        dir);
  ASSERT_EQ(r.status, 0) << r.err;
  r = crush_post("batch " + (dir / "runs").string() + " --out " + (dir / "batch").string(), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::map<std::string, std::string> first_column = {
      {"product/bins.csv", "lower_mm"}, {"product/sieves.csv", "sieve_mm"}, {"own_bins.csv", "lower_mm"},
      {"batch/batch_rpm.csv", "C"},     {"batch/batch_classes.csv", "C"}};
  for (const auto &[name, column] : first_column) {
    const std::string text = slurp(dir / name);
    const std::string line = text.substr(0, text.find('\n'));
    EXPECT_EQ(line.rfind(column + ",", 0), 0u) << name << ": " << line;
    EXPECT_EQ(text.find('#'), std::string::npos) << name;
    fs::path sidecar = dir / name;
    sidecar.replace_extension(".json");
    ASSERT_TRUE(fs::exists(sidecar)) << sidecar;
    const nlohmann::json meta = read_json(sidecar);
    EXPECT_EQ(meta["table"], fs::path(name).filename().string());
    EXPECT_EQ(meta["size_definition"], "d_eq") << name;
    std::string columns;
    for (const auto &c : meta["columns"]) columns += (columns.empty() ? "" : ",") + c.get<std::string>();
    EXPECT_EQ(columns, line) << name;
  }
  EXPECT_EQ(read_json(dir / "product/bins.json")["bin_mm"].get<double>(), 1.0);
  EXPECT_EQ(read_json(dir / "batch/batch.json")["size_definition"], "d_eq");  // batch.csv's metadata
  EXPECT_EQ(slurp(dir / "batch/batch.csv").rfind("C,", 0), 0u);
}

TEST(PostEvents, CountsPerGenerationAndEnergyAtBreakage) {
  const fs::path dir = fresh_dir("events");
  const std::string head = "# crush-events v1\ntime,step,kind,id,generation,size,e_c,energy_before,energy_after,damage,t10,fragments,fines_mass\n";
  write(dir / "events.csv", head +
                                "0.001,10,damage,1,0,0.02,50,200,160,0.2,0,0,0\n"
                                "0.002,20,damage,1,0,0.02,100,160,100,0.375,0,0,0\n"
                                "0.003,30,breakage,1,0,0.02,300,100,0,0,20,8,0.0001\n"
                                "0.004,40,breakage,5,1,0.008,500,400,0,0,30,4,0.00002\n"
                                "0.005,50,breakage,6,1,0.006,700,450,0,0,40,3,0\n");
  const Result r = crush_post("events " + (dir / "events.csv").string() + " --json " + (dir / "e.json").string(), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = read_json(dir / "e.json");
  EXPECT_EQ(j["count"], 5);
  ASSERT_EQ(j["generations"].size(), 2u);
  EXPECT_EQ(j["generations"][0]["damage_events"], 2);
  EXPECT_EQ(j["generations"][0]["breakage_events"], 1);
  EXPECT_EQ(j["generations"][0]["fragments"], 8);
  EXPECT_NEAR(j["generations"][0]["damage"]["mean"].get<double>(), 0.2875, 1e-12);
  EXPECT_EQ(j["generations"][1]["breakage_events"], 2);
  EXPECT_NEAR(j["generations"][1]["e_c_breakage_J_per_kg"]["mean"].get<double>(), 600.0, 1e-9);
  EXPECT_NEAR(j["generations"][1]["t10_percent"]["max"].get<double>(), 40.0, 1e-12);
  EXPECT_NEAR(j["generations"][1]["fines_mass_kg"].get<double>(), 2e-5, 1e-15);

  write(dir / "bad.csv", head + "0.001,10,damage,1,0,0.02,50,200,160,1.5,0,0,0\n");
  const Result bad = crush_post("events " + (dir / "bad.csv").string() + " --json " + (dir / "bad.json").string(), dir);
  EXPECT_NE(bad.status, 0);
  EXPECT_NE(bad.err.find((dir / "bad.csv").string() + ":3: damage = 1.5"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(dir / "bad.json"));
}

TEST(PostShapes, PolyhedraAtTheirPosesWithCellDataAndAPicture) {
  const fs::path dir = fresh_dir("shapes");
  write(dir / "ledger.csv", example_ledger());
  std::string shapes = "# crush-shapes v1\nid,x,y,z\n";
  for (int id = 2; id <= 5; ++id)
    for (int corner = 0; corner < 8; ++corner) {
      const double h = 1e-3 * (id == 2 ? 6 : 1);
      shapes += std::to_string(id) + "," + std::to_string(corner & 1 ? h : -h) + "," +
                std::to_string(corner & 2 ? h : -h) + "," + std::to_string(corner & 4 ? h : -h) + "\n";
    }
  write(dir / "shapes.csv", shapes);
  const Result r = crush_post("shapes " + (dir / "ledger.csv").string() + " --vtp " + (dir / "f.vtp").string() +
                                  " --png " + (dir / "f.png").string() + " --width 320 --height 240",
                              dir);
  ASSERT_EQ(r.status, 0) << r.err;
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName((dir / "f.vtp").c_str());
  reader->Update();
  vtkPolyData *data = reader->GetOutput();
  EXPECT_EQ(data->GetNumberOfPolys(), 4 * 12);  // four cubes, two triangles per face
  for (const char *array : {"id", "parent", "generation", "size_d_eq_m"})
    EXPECT_NE(data->GetCellData()->GetArray(array), nullptr) << array;
  double bounds[6];
  data->GetBounds(bounds);
  EXPECT_NEAR(bounds[0], -6e-3, 1e-9);  // body 2 at the origin, half-width 6 mm
  EXPECT_NEAR(bounds[1], 0.06 + 1e-3, 1e-9);  // body 5 at x = 60 mm, half-width 1 mm
  expect_png(dir / "f.png");
  // the gallery: the four fragments side by side by size, to scale with a scale bar
  const Result gallery = crush_post("shapes " + (dir / "ledger.csv").string() + " --gallery " + (dir / "g.png").string() +
                                        " --width 320 --height 240",
                                    dir);
  ASSERT_EQ(gallery.status, 0) << gallery.err;
  expect_png(dir / "g.png");

  write(dir / "missing.csv", "# crush-shapes v1\nid,x,y,z\n2,0,0,0\n");
  const Result bad = crush_post("shapes " + (dir / "ledger.csv").string() + " --shapes " + (dir / "missing.csv").string() +
                                    " --vtp " + (dir / "bad.vtp").string(),
                                dir);
  EXPECT_NE(bad.status, 0);
  EXPECT_NE(bad.err.find("body id"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(dir / "bad.vtp"));
}

}  // namespace
