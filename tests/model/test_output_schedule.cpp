// Output at intervals of simulated time (src/model/output_schedule.h): one output per multiple of the
// interval at the first clock reading at or after it, whatever the steps; the .pvd text.
#include "model/output_schedule.h"

#include <gtest/gtest.h>

#include <vector>

namespace crush {
namespace {

// Steps of a timestep that drops 5x and grows back: an output at the first step at or after every
// multiple of 1e-3 s, none skipped, none twice.
TEST(OutputSchedule, FirstStepAtOrAfterEveryMultipleWhateverTheTimestep) {
  OutputSchedule schedule(1e-3);
  schedule.start(0.0);
  schedule.written(0.0);  // the output at the start (fix crush/output: the dump at set-up)
  double t = 0.0;
  std::vector<double> written;
  for (int step = 0; t < 0.01; ++step) {
    const double dt = t < 0.003 ? 7e-5 : t < 0.007 ? 1.4e-5 : 9e-5;
    t += dt;
    if (schedule.due(t)) {
      written.push_back(t);
      schedule.written(t);
      EXPECT_LT(t - dt, 1e-3 * written.size()) << "late: the step before was already past the multiple";
    }
  }
  ASSERT_EQ(written.size(), 10u);
  for (std::size_t k = 0; k < written.size(); ++k) EXPECT_GE(written[k], 1e-3 * (k + 1) - 1e-12) << k;
}

TEST(OutputSchedule, ClockWithOffsetAndReadingsJustBelowAMultiple) {
  OutputSchedule schedule(0.002);
  schedule.start(0.0979);            // the rotary deck's clock starts after the analytic fall
  EXPECT_DOUBLE_EQ(schedule.next(), 0.098);
  EXPECT_FALSE(schedule.due(0.0979));
  EXPECT_TRUE(schedule.due(0.098 - 1e-13));  // rounding below the multiple counts as on it
  schedule.written(0.098 - 1e-13);
  EXPECT_DOUBLE_EQ(schedule.next(), 0.1);
  schedule.written(0.1031);          // a long step past a multiple: the next is the one after
  EXPECT_NEAR(schedule.next(), 0.104, 1e-15);
  EXPECT_THROW(OutputSchedule(0.0), std::invalid_argument);
  EXPECT_THROW(OutputSchedule(-1.0), std::invalid_argument);
}

TEST(OutputSchedule, CollectionTextAndDumpFileNames) {
  EXPECT_EQ(dump_file_name("out/vtk/particles_*.vtp", 1544), "out/vtk/particles_1544.vtp");
  EXPECT_EQ(dump_file_name("tester.stl", 7), "tester.stl");
  const std::string text = pvd_collection({{0.0, "vtk/p_0.vtp"}, {5.0089388315874445e-05, "vtk/p_&1.vtp"}});
  EXPECT_EQ(text,
            "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n  <Collection>\n"
            "    <DataSet timestep=\"0\" part=\"0\" file=\"vtk/p_0.vtp\"/>\n"
            "    <DataSet timestep=\"5.0089388315874445e-05\" part=\"0\" file=\"vtk/p_&amp;1.vtp\"/>\n"
            "  </Collection>\n</VTKFile>\n");
  const std::vector<CollectionEntry> back = read_pvd_collection(text);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[1].time, 5.0089388315874445e-05);
  EXPECT_EQ(back[1].file, "vtk/p_&1.vtp");
}

}  // namespace
}  // namespace crush

// The time series' rows: non-integer numbers to the digits asked, integers and words untouched.
TEST(OutputSchedule, RoundedRowKeepsIntegersAndRoundsTheRest) {
  EXPECT_EQ(crush::rounded_row("0.38515783913563319814 1379623 44 4.9346027894314743e-06 nan abc", 10),
            "0.3851578391 1379623 44 4.934602789e-06 nan abc");
  EXPECT_EQ(crush::rounded_row("  1e5   2.50000000000000000000  -0 ", 10), "100000 2.5 -0");
  EXPECT_EQ(crush::rounded_row("0.1 0.30000000000000004", 17), "0.10000000000000001 0.30000000000000004");
  EXPECT_EQ(crush::rounded_row("", 10), "");
}
