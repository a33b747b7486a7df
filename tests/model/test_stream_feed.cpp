// The stream's feed (src/model/stream_feed.h) and its measures (src/model/stream_measures.h).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include "model/stream_feed.h"
#include "model/stream_measures.h"

using namespace crush::stream;

namespace {

std::string error_of(const std::function<void()> &f) {
  try {
    f();
  } catch (const std::exception &e) {
    return e.what();
  }
  return "";
}

std::vector<FeedClass> two_classes() {
  return {{5, 20.0, 0.009, 0.5}, {7, 20.0, 0.0076, 0.5}};
}

}  // namespace

TEST(StreamFeed, RateUnits) {
  EXPECT_DOUBLE_EQ(rate_kg_per_s("rate", "0.5", "kg/s"), 0.5);
  EXPECT_DOUBLE_EQ(rate_kg_per_s("rate", "3.6", "t/h"), 1.0);
  EXPECT_NE(error_of([] { rate_kg_per_s("rate", "1", "kg/h"); }).find("allowed are kg/s, t/h"), std::string::npos);
  EXPECT_NE(error_of([] { rate_kg_per_s("rate", "0", "kg/s"); }).find("rate"), std::string::npos);
  EXPECT_NE(error_of([] { rate_kg_per_s("rate", "fast", "kg/s"); }).find("fast"), std::string::npos);
}

TEST(StreamFeed, MixListsAreCheckedAndNormalised) {
  const auto mix = parse_mix("mix", "5:0.3333,7:0.6667", 1, 7, true, "");
  ASSERT_EQ(mix.size(), 2u);
  EXPECT_DOUBLE_EQ(mix[0].fraction + mix[1].fraction, 1.0);
  EXPECT_EQ(parse_mix("mix", "7", 1, 7, true, "")[0].fraction, 1.0);
  for (const char *bad : {"8:1", "5:0.5,7:0.6", "5:0.5,5:0.5", "abc", "5:-1,7:2", "5:0.5,", "2.5:1", ""}) {
    const std::string message = error_of([&] { parse_mix("mix", bad, 1, 7, true, ""); });
    EXPECT_NE(message.find("keyword mix: '" + std::string(bad) + "' is not allowed"), std::string::npos) << bad << ": " << message;
    EXPECT_NE(message.find("allowed is"), std::string::npos) << message;
  }
}

// Drawn by number so that the mass fed follows the mass fractions: the lighter class is drawn more often.
TEST(StreamFeed, ClassesFollowMassFractions) {
  const FeedMix mix(two_classes());
  std::map<int, double> mass;
  double total = 0.0;
  for (long long k = 0; k < 20000; ++k) {
    const FeedClass &c = mix.classes()[mix.draw(3, k, 0, 0.002, 0.01).klass];
    mass[c.shape] += c.mass;
    total += c.mass;
  }
  EXPECT_NEAR(mass[5] / total, 0.5, 0.02);
  EXPECT_NEAR(mass[7] / total, 0.5, 0.02);
  EXPECT_NEAR(mix.mean_mass(), 1.0 / (0.5 / 0.009 + 0.5 / 0.0076), 1e-12);
}

// Pure in (seed, k, attempt): the same draw every time; another attempt moves the start, not the class.
TEST(StreamFeed, DrawsArePureAndInsideTheZone) {
  const FeedMix mix(two_classes());
  for (long long k = 0; k < 200; ++k) {
    const FeedDraw a = mix.draw(9, k, 0, 0.002, 0.01), b = mix.draw(9, k, 0, 0.002, 0.01), c = mix.draw(9, k, 1, 0.002, 0.01);
    EXPECT_EQ(a.klass, b.klass);
    EXPECT_EQ(a.offset, b.offset);
    EXPECT_EQ(a.klass, c.klass);
    EXPECT_NE(a.offset, c.offset);
    EXPECT_LE(std::hypot(a.offset.x(), a.offset.y()), 0.002);
    EXPECT_GE(a.offset.z(), 0.0);
    EXPECT_LE(a.offset.z(), 0.01);
    EXPECT_NEAR(a.orientation.norm(), 1.0, 1e-12);
  }
}

TEST(StreamFeed, FallTime) {
  EXPECT_NEAR(fall_time(0.1, 2.0, 0.0), 0.05, 1e-15);
  const double t = fall_time(0.05, 1.0, 9.8);
  EXPECT_NEAR(1.0 * t + 0.5 * 9.8 * t * t, 0.05, 1e-12);
}

// A made-up stream: 1 kg/s fed for 1 s, discharge starting at 0.3 s at the same rate, so the
// hold-up levels at 0.3 kg and the residence time (Little) is 0.3 s; the walls do 100 J per kg fed.
TEST(StreamMeasures, SteadyStateThroughputResidenceEnergy) {
  StreamSeries series;
  for (int i = 0; i <= 1000; ++i) {
    const double t = 1e-3 * i, fed = t, out = std::max(0.0, t - 0.3);
    series.rows.push_back({t, std::floor(fed * 100), fed, fed - out, out, 10, 0, 100.0 * fed});
  }
  std::vector<FedRecord> feeds;
  crush::Ledger ledger;
  std::vector<crush::BreakageEvent> events;
  for (int k = 0; k < 100; ++k) {
    feeds.push_back({k, k + 1, 0.01 * k, 7, 20.0, 0.01});
    if (k % 4 == 0) {  // every fourth breaks, the others leave whole
      crush::BreakageEvent e;
      e.kind = crush::EventKind::breakage;
      e.id = k + 1;
      e.time = 0.01 * k + 0.05;
      events.push_back(e);
    } else {
      crush::LedgerRow row;
      row.kind = crush::LedgerKind::retired;
      row.id = k + 1;
      row.mass = 0.01;
      ledger.rows.push_back(row);
    }
  }
  StreamOptions options;
  options.window = 0.1;
  options.omega = 100.0;
  const StreamSummary s = analyse_stream(series, feeds, events, ledger, options);
  ASSERT_TRUE(s.steady_from.has_value());
  EXPECT_NEAR(*s.steady_from, 0.3, 1e-9);
  EXPECT_NEAR(*s.throughput, 1.0, 1e-9);
  EXPECT_NEAR(*s.residence_time, 0.3, 0.01);
  EXPECT_NEAR(*s.power, 100.0, 1e-6);
  EXPECT_NEAR(*s.torque, 1.0, 1e-8);
  EXPECT_NEAR(*s.steady_specific_energy, 100.0 / 3600.0, 1e-9);
  EXPECT_NEAR(s.broken_fraction, 0.25, 1e-12);
  EXPECT_EQ(s.particles_passed, 100);
  EXPECT_NEAR(s.first_breakage_delay.front(), 0.05, 1e-12);
  for (const StreamWindow &w : s.windows) EXPECT_EQ(w.steady, w.t0 >= 0.3 - 1e-9) << w.t0;
}

TEST(StreamMeasures, NoSteadyStateWithoutDischarge) {
  StreamSeries series;
  for (int i = 0; i <= 100; ++i) series.rows.push_back({1e-3 * i, 0, 1e-3 * i, 1e-3 * i, 0, 1, 0, 0});
  const StreamSummary s = analyse_stream(series, {}, {}, {}, StreamOptions{});
  EXPECT_FALSE(s.steady_from.has_value());
  EXPECT_FALSE(s.throughput.has_value());
}

TEST(StreamMeasures, ReadersRefuseOtherVersionsAndBadRows) {
  const std::string dir = std::filesystem::temp_directory_path() / "crush_test_stream";
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/a.csv") << "# crush-stream v2\n";
  EXPECT_NE(error_of([&] { read_stream_series(dir + "/a.csv"); }).find("version"), std::string::npos);
  std::ofstream(dir + "/b.csv") << "# crush-stream v1 rate=1\ntime,fed,fed_mass,holdup_mass,discharged_mass,simulated_bodies,breakage_events,wall_work\n"
                                   "0.1,1,1,1,0,1,0,x\n";
  EXPECT_NE(error_of([&] { read_stream_series(dir + "/b.csv"); }).find("b.csv:3"), std::string::npos);
  std::ofstream(dir + "/c.csv") << "# crush-feed v1\nk,id,time,shape,size_mm,mass,x,y,z\n0,1,0.1,7,20,0.0076,0,0,0.1\n";
  ASSERT_EQ(read_feed(dir + "/c.csv").size(), 1u);
  EXPECT_EQ(read_feed(dir + "/c.csv")[0].shape, 7);
  std::filesystem::remove_all(dir);
}
