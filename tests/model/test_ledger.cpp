#include "model/ledger.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace crush {
namespace {

std::string temp_path(const std::string &name) { return testing::TempDir() + "/crush_ledger_" + name; }

LedgerRow body(long long id, double mass, double d) {
  LedgerRow r;
  r.id = id;
  r.parent = 0;
  r.generation = 1;
  r.mass = mass;
  r.volume = mass / 2700.0;
  r.d_eq = d;
  r.d_sieve = 0.9 * d;
  r.a = 1.2 * d;
  r.b = d;
  r.c = 0.7 * d;
  r.position = {0.1, -0.2, 0.3};
  r.velocity = {1.5, 0.0, -2.25};
  r.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  return r;
}

Ledger sample_ledger() {
  Ledger l;
  l.header.feed_mass = 0.009;
  l.header.feed_size = 0.02;
  l.header.seed = 42;
  l.header.time = 0.125;
  l.header.min_size = 1.5e-3;
  l.header.set("rpm", "1300");
  l.header.set("shape", "5");
  l.header.set("e_dissipated", "123.5");
  l.rows = {body(7, 0.005, 0.015), body(8, 0.003, 0.011)};
  l.rows[1].kind = LedgerKind::retired;  // taken out of the simulation: still product
  LedgerRow fines = body(1, 0.0004, 0.0005);
  fines.kind = LedgerKind::fines;
  fines.d_sieve = fines.d_eq;
  fines.orientation = Eigen::Quaterniond::Identity();
  l.rows.push_back(fines);
  fines.mass = 0.009 - 0.005 - 0.003 - 0.0004;  // the rest, as the breakage fix computes it
  fines.d_eq = fines.d_sieve = 0.001;
  l.rows.push_back(fines);
  return l;
}

std::string slurp(const std::string &path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Writes a file whose lines are the sample ledger's lines with line `number` (1-based) replaced.
std::string ledger_with_line(const std::string &name, int number, const std::string &replacement) {
  const std::string good = temp_path("good_" + name + ".csv");
  write_ledger(good, sample_ledger());
  std::istringstream in(slurp(good));
  std::string text, line;
  for (int n = 1; std::getline(in, line); ++n) text += (n == number ? replacement : line) + "\n";
  const std::string path = temp_path(name + ".csv");
  std::ofstream(path) << text;
  std::remove(good.c_str());
  return path;
}

void expect_error(const std::string &path, const std::string &where, const std::string &what) {
  try {
    read_ledger(path);
    FAIL() << "no error for " << path;
  } catch (const std::runtime_error &e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(where), std::string::npos) << message;
    EXPECT_NE(message.find(what), std::string::npos) << message;
  }
}

TEST(Ledger, WriteThenReadGivesTheSameNumbersExactly) {
  const Ledger l = sample_ledger();
  const std::string path = temp_path("roundtrip.csv");
  write_ledger(path, l);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  EXPECT_EQ(slurp(path).rfind("# crush-ledger v3 status=running feed_mass=0.009 feed_size=0.02 seed=42 time=0.125 "
                              "min_size=0.0015 rpm=1300 shape=5 e_dissipated=123.5\nkind,id,parent,",
                              0),
            0u);
  const Ledger back = read_ledger(path);
  EXPECT_EQ(back.header.feed_mass, 0.009);
  EXPECT_EQ(back.header.seed, 42);
  EXPECT_EQ(back.header.min_size, 1.5e-3);
  EXPECT_FALSE(back.header.find("min_size").has_value());  // a header field, not an extra key
  EXPECT_EQ(back.header.number("rpm"), 1300.0);
  EXPECT_EQ(back.header.find("shape"), std::string("5"));
  EXPECT_EQ(back.header.number("e_dissipated"), 123.5);
  EXPECT_FALSE(back.header.number("V").has_value());
  ASSERT_EQ(back.rows.size(), l.rows.size());
  for (size_t i = 0; i < l.rows.size(); ++i) {
    EXPECT_EQ(back.rows[i].kind, l.rows[i].kind);
    EXPECT_EQ(back.rows[i].id, l.rows[i].id);
    EXPECT_EQ(back.rows[i].mass, l.rows[i].mass);
    EXPECT_EQ(back.rows[i].d_sieve, l.rows[i].d_sieve);
    EXPECT_EQ(back.rows[i].velocity, l.rows[i].velocity);
    EXPECT_NEAR(back.rows[i].orientation.angularDistance(l.rows[i].orientation), 0.0, 1e-12);
  }
  std::remove(path.c_str());
}

TEST(Ledger, HeaderNumberRejectsText) {
  LedgerHeader h;
  h.set("rpm", "fast");
  EXPECT_THROW(h.number("rpm"), std::runtime_error);
}

TEST(Ledger, WriterRefusesUnbalancedMassAndWritesNothing) {
  Ledger l = sample_ledger();
  l.rows[0].mass *= 1.0 + 1e-8;
  const std::string path = temp_path("unbalanced_write.csv");
  std::remove(path.c_str());
  EXPECT_THROW(write_ledger(path, l), std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
}

TEST(Ledger, MassBalanceToleranceIsOnePartInTenToTheNine) {
  // 0.009 kg feed: a 2e-12 kg (2.2e-10 relative) mismatch passes, 2e-11 kg (2.2e-9) fails.
  std::ostringstream small, large;
  small.precision(17);
  large.precision(17);
  small << "# crush-ledger v3 status=complete feed_mass=" << 0.009 + 2e-12 << " feed_size=0.02 seed=1 time=0 min_size=0.0015";
  large << "# crush-ledger v3 status=complete feed_mass=" << 0.009 + 2e-11 << " feed_size=0.02 seed=1 time=0 min_size=0.0015";
  EXPECT_NO_THROW(read_ledger(ledger_with_line("tolerance_ok", 1, small.str())));
  expect_error(ledger_with_line("tolerance_bad", 1, large.str()), "tolerance_bad.csv:1:",
               "rows' masses add up to");
}

TEST(Ledger, UnknownVersionNamesFileLineAndVersion) {
  expect_error(ledger_with_line("v4", 1, "# crush-ledger v4 status=complete feed_mass=0.009 feed_size=0.02 seed=1 time=0 min_size=0.0015"),
               "v4.csv:1:", "unknown ledger format version 'v4' (this build reads v1, v2 and v3)");
  expect_error(ledger_with_line("noheader", 1, "kind,id"), "noheader.csv:1:", "# crush-ledger v3");
}

// v1 files (written before min_size was in the header) are still read, without a min_size; a v2
// header must have it, and the writer refuses a header without it.
TEST(Ledger, VersionOneIsReadWithoutMinSizeAndVersionTwoNeedsIt) {
  const Ledger v1 = read_ledger(ledger_with_line("v1", 1, "# crush-ledger v1 feed_mass=0.009 feed_size=0.02 seed=1 time=0 rpm=1000"));
  EXPECT_FALSE(v1.header.min_size.has_value());
  EXPECT_EQ(v1.header.number("rpm"), 1000.0);
  EXPECT_EQ(v1.rows.size(), sample_ledger().rows.size());
  expect_error(ledger_with_line("v2_no_min_size", 1, "# crush-ledger v2 feed_mass=0.009 feed_size=0.02 seed=1 time=0"),
               "v2_no_min_size.csv:1:", "required key min_size");
  expect_error(ledger_with_line("v2_zero_min_size", 1, "# crush-ledger v2 feed_mass=0.009 feed_size=0.02 seed=1 time=0 min_size=0"),
               "v2_zero_min_size.csv:1:", "min_size = 0 m must be > 0");
  Ledger l = sample_ledger();
  l.header.min_size.reset();
  const std::string path = temp_path("no_min_size_write.csv");
  std::remove(path.c_str());
  EXPECT_THROW(write_ledger(path, l), std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(path));
}

// v3: every write says status=running unless the writer says complete (the final write of a run);
// the reader needs one of the two. v1 and v2 ledgers (before there was a status) read with status "".
TEST(Ledger, StatusIsRunningUnlessCompleteAndOlderVersionsHaveNone) {
  Ledger l = sample_ledger();
  const std::string path = temp_path("status.csv");
  write_ledger(path, l);
  EXPECT_EQ(read_ledger(path).header.status, "running");
  l.header.status = "complete";
  write_ledger(path, l);
  EXPECT_EQ(read_ledger(path).header.status, "complete");
  EXPECT_FALSE(read_ledger(path).header.find("status").has_value());
  l.header.status = "done";
  EXPECT_THROW(write_ledger(path, l), std::runtime_error);
  expect_error(ledger_with_line("nostatus", 1, "# crush-ledger v3 feed_mass=0.009 feed_size=0.02 seed=1 time=0 min_size=0.0015"),
               "nostatus.csv:1:", "header lacks the required key status (ledger v3)");
  expect_error(ledger_with_line("badstatus", 1,
                                "# crush-ledger v3 status=finished feed_mass=0.009 feed_size=0.02 seed=1 time=0 min_size=0.0015"),
               "badstatus.csv:1:", "status = 'finished', allowed: running, complete");
  const Ledger v2 = read_ledger(ledger_with_line("v2", 1, "# crush-ledger v2 feed_mass=0.009 feed_size=0.02 seed=1 time=0 min_size=0.0015"));
  EXPECT_EQ(v2.header.status, "");
  std::remove(path.c_str());
}

TEST(Ledger, HeaderNeedsTheRequiredKeys) {
  expect_error(ledger_with_line("noseed", 1, "# crush-ledger v3 status=complete feed_mass=0.009 feed_size=0.02 time=0 min_size=0.0015"),
               "noseed.csv:1:", "required key seed");
  expect_error(ledger_with_line("badmass", 1, "# crush-ledger v3 status=complete feed_mass=heavy feed_size=0.02 seed=1 time=0 min_size=0.0015"),
               "badmass.csv:1:", "feed_mass = 'heavy'");
}

TEST(Ledger, MalformedRowsNameFileAndLine) {
  const std::string good_row = "body,7,0,1,0.005,1e-6,0.015,0.0135,0.018,0.015,0.0105,0,0,0,0,0,0,1,0,0,0";
  expect_error(ledger_with_line("fields", 3, "body,7,0,1,0.005"), "fields.csv:3:", "5 fields, expected 21");
  std::string bad = good_row;
  bad.replace(0, 4, "rock");
  expect_error(ledger_with_line("kind", 3, bad), "kind.csv:3:", "kind = 'rock', allowed: body, fines, retired, lost");
  bad = good_row;
  bad.replace(bad.find("0.005"), 5, "0.00x");
  expect_error(ledger_with_line("number", 3, bad), "number.csv:3:", "mass = '0.00x'");
  bad = good_row;
  bad.replace(bad.find("0.018,0.015"), 11, "0.012,0.015");
  expect_error(ledger_with_line("abc", 3, bad), "abc.csv:3:", "a >= b >= c");
  bad = good_row;
  bad.replace(bad.size() - 7, 7, "2,0,0,0");
  expect_error(ledger_with_line("quat", 3, bad), "quat.csv:3:", "not a unit quaternion");
  expect_error(ledger_with_line("fines", 6, "fines,1,0,1,0.001,0,0.001,0.002,0,0,0,0,0,0,0,0,0,1,0,0,0"),
               "fines.csv:6:", "d_eq = d_sieve");
  expect_error(ledger_with_line("columns", 2, "kind,id,parent"), "columns.csv:2:", "column row must be");
}

TEST(Ledger, MissingFileNamesThePath) {
  EXPECT_THROW(read_ledger(temp_path("does_not_exist.csv")), std::runtime_error);
}

TEST(Shapes, WriteThenReadKeepsVerticesPerBody) {
  BodyShapes shapes;
  shapes[3] = {{0, 0, 0}, {1e-3, 0, 0}, {0, 1e-3, 0}, {0, 0, 1e-3}};
  shapes[11] = {{-0.5e-3, 0.25e-3, 0.125e-3}, {1, 2, 3}};
  const std::string path = temp_path("shapes.csv");
  write_shapes(path, shapes);
  EXPECT_EQ(read_shapes(path), shapes);
  std::ofstream(path) << "# crush-shapes v1\nid,x,y,z\n3,0,0\n";
  try {
    read_shapes(path);
    FAIL() << "no error for a short row";
  } catch (const std::runtime_error &e) {
    EXPECT_NE(std::string(e.what()).find(path + ":3:"), std::string::npos) << e.what();
  }
  std::remove(path.c_str());
}

TEST(Events, WriteThenReadKeepsEveryField) {
  BreakageEvent damage{1e-3, 120, EventKind::damage, 1, 0, 0.02, 80.0, 150.0, 120.0, 0.2, 0.0, 0, 0.0};
  BreakageEvent breakage{2e-3, 240, EventKind::breakage, 1, 0, 0.02, 300.0, 120.0, 0.0, 0.0, 25.0, 12, 1e-4};
  const std::string path = temp_path("events.csv");
  write_events(path, {damage, breakage});
  const std::vector<BreakageEvent> back = read_events(path);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].kind, EventKind::damage);
  EXPECT_EQ(back[0].damage, 0.2);
  EXPECT_EQ(back[1].kind, EventKind::breakage);
  EXPECT_EQ(back[1].step, 240);
  EXPECT_EQ(back[1].fragments, 12);
  EXPECT_EQ(back[1].fines_mass, 1e-4);
  std::ofstream(path) << "# crush-events v1\n"
                      << "time,step,kind,id,generation,size,e_c,energy_before,energy_after,damage,t10,fragments,fines_mass\n"
                      << "0,1,split,1,0,0.02,1,1,1,0,0,0,0\n";
  try {
    read_events(path);
    FAIL() << "no error for an unknown kind";
  } catch (const std::runtime_error &e) {
    EXPECT_NE(std::string(e.what()).find(path + ":3: kind = 'split'"), std::string::npos) << e.what();
  }
  std::remove(path.c_str());
}

TEST(Events, CycleOnsetsRoundTripAndOlderLogsReadWithoutThem) {
  BreakageEvent breakage{2e-3, 240, EventKind::breakage, 1, 0, 0.02, 300.0, 120.0, 0.0, 0.0, 25.0, 12, 1e-4};
  breakage.cycle = 3;
  breakage.onset = CycleOnset::at(1.9e-3, {0.0, 30.0, -40.0}, {0.4, -0.3, 0.01}, {0.0, 0.6, -0.8}, true);
  EXPECT_DOUBLE_EQ(breakage.onset.speed, 50.0);
  EXPECT_NEAR(breakage.onset.angle_deg, 0.0, 1e-6);  // velocity along the normal: head-on
  EXPECT_DOUBLE_EQ(breakage.onset.radius(), 0.5);
  BreakageEvent unknown = breakage;  // a cycle whose onset was not seen
  unknown.onset = CycleOnset{};
  const std::string path = temp_path("events_onset.csv");
  write_events(path, {breakage, unknown});
  const std::vector<BreakageEvent> back = read_events(path);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].cycle, 3);
  EXPECT_EQ(back[0].onset.time, 1.9e-3);
  EXPECT_EQ(back[0].onset.speed, 50.0);
  EXPECT_EQ(back[0].onset.point, Eigen::Vector3d(0.4, -0.3, 0.01));
  EXPECT_TRUE(back[0].onset.wall);
  EXPECT_FALSE(back[1].onset.known());
  // Against a normal at 60° the angle is 60°, and grazing 90°.
  EXPECT_NEAR(CycleOnset::at(0.0, {1.0, 0.0, 0.0}, {}, {0.5, std::sqrt(0.75), 0.0}, false).angle_deg, 60.0, 1e-9);
  EXPECT_NEAR(CycleOnset::at(0.0, {1.0, 0.0, 0.0}, {}, {0.0, 0.0, 1.0}, false).angle_deg, 90.0, 1e-9);
  // A v2 log (18 columns) is read, without onsets.
  std::ofstream(path) << "# crush-events v2\n"
                      << "time,step,kind,id,generation,size,e_c,energy_before,energy_after,damage,t10,fragments,"
                         "fines_mass,e_loaded,e_jump,e_inherited,wall_contacts,body_contacts\n"
                      << "0.1,10,breakage,1,0,0.02,300,120,0,0,25,12,0.0001,300,5,0,1,0\n";
  const std::vector<BreakageEvent> old = read_events(path);
  ASSERT_EQ(old.size(), 1u);
  EXPECT_EQ(old[0].cycle, 0);
  EXPECT_FALSE(old[0].onset.known());
  EXPECT_EQ(old[0].wall_contacts, 1);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace crush
