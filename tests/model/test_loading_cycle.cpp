// Loading cycles of one body: start, peak, end, breakage during loading, inherited energy.
#include "model/loading_cycle.h"

#include <gtest/gtest.h>

namespace crush::tavares {
namespace {

using Verdict = LoadingCycle::Verdict;

TEST(LoadingCycle, PeakOfACycleIsReportedWhenItEnds) {
  LoadingCycle c;
  EXPECT_EQ(c.update(0.05, 100.0, 0.1, true), Verdict::none);  // below e_min: no cycle
  EXPECT_FALSE(c.loading());
  for (double e : {1.0, 20.0, 60.0, 35.0, 2.0}) EXPECT_EQ(c.update(e, 100.0, 0.1, true), Verdict::none);
  EXPECT_TRUE(c.loading());
  EXPECT_EQ(c.update(0.0, 100.0, 0.1, true), Verdict::ended);
  EXPECT_DOUBLE_EQ(c.peak(), 60.0);
  c.reset();
  EXPECT_EQ(c.update(0.0, 100.0, 0.1, true), Verdict::none);
}

TEST(LoadingCycle, BreaksAsSoonAsTheEnergyExceedsTheStrength) {
  LoadingCycle c;
  EXPECT_EQ(c.update(50.0, 100.0, 0.1, true), Verdict::none);
  EXPECT_EQ(c.update(100.5, 100.0, 0.1, true), Verdict::breaks);
  EXPECT_DOUBLE_EQ(c.energy(), 100.5);
  LoadingCycle unbreakable;
  EXPECT_EQ(unbreakable.update(500.0, 100.0, 0.1, false), Verdict::none);
  EXPECT_DOUBLE_EQ(unbreakable.peak(), 500.0);
}

TEST(LoadingCycle, InheritedEnergyDoesNotCountInTheFirstCycle) {
  LoadingCycle c;
  c.inherit(5000.0);
  EXPECT_EQ(c.update(5000.0, 200.0, 0.1, true), Verdict::none);
  EXPECT_EQ(c.update(5150.0, 200.0, 0.1, true), Verdict::none);  // gained 150 < 200
  EXPECT_DOUBLE_EQ(c.peak(), 150.0);
  EXPECT_EQ(c.update(5250.0, 200.0, 0.1, true), Verdict::breaks);  // gained 250 > 200
  EXPECT_DOUBLE_EQ(c.energy(), 250.0);
  // A cycle that ends while the inherited contact still holds its energy: the offset stays, so the
  // next step does not count that contact in full (a jump of e_c by all of it).
  c.reset();
  EXPECT_EQ(c.update(5100.0, 200.0, 0.1, true), Verdict::none);
  EXPECT_DOUBLE_EQ(c.energy(), 100.0);
  EXPECT_DOUBLE_EQ(c.largest_rise(), 0.0);  // from 250 at the last step: no rise
  EXPECT_EQ(c.update(0.0, 200.0, 0.1, true), Verdict::ended);  // free: the offset is gone
  c.reset();
  EXPECT_EQ(c.update(300.0, 200.0, 0.1, true), Verdict::breaks);  // later cycles count in full
}

// A body without contacts is free: an inherited offset kept across a cycle's end goes, and the
// next impact counts in full (and from zero for its one-step rise).
TEST(LoadingCycle, FreeBodyKeepsNoInheritedOffset) {
  LoadingCycle c;
  c.inherit(400.0);
  EXPECT_EQ(c.update(400.0, 200.0, 0.1, true), Verdict::none);
  c.reset();
  EXPECT_DOUBLE_EQ(c.inherited(), 400.0);
  c.free();
  EXPECT_DOUBLE_EQ(c.inherited(), 0.0);
  EXPECT_EQ(c.update(150.0, 200.0, 0.1, true), Verdict::none);
  EXPECT_DOUBLE_EQ(c.largest_rise(), 150.0);
  EXPECT_EQ(c.update(250.0, 200.0, 0.1, true), Verdict::breaks);
}

// The cycle's provenance: the energy loaded (sum of the rises of e_c) and the largest rise in one
// step, from the cycle's start.
TEST(LoadingCycle, RecordsLoadedEnergyAndLargestOneStepRise) {
  LoadingCycle c;
  for (const double e : {10.0, 40.0, 30.0, 90.0}) EXPECT_EQ(c.update(e, 200.0, 0.1, true), Verdict::none);
  EXPECT_DOUBLE_EQ(c.loaded(), 10.0 + 30.0 + 60.0);
  EXPECT_DOUBLE_EQ(c.largest_rise(), 60.0);
  EXPECT_EQ(c.update(450.0, 200.0, 0.1, true), Verdict::breaks);  // a jump of 360 in one step
  EXPECT_DOUBLE_EQ(c.largest_rise(), 360.0);
  c.reset();
  EXPECT_DOUBLE_EQ(c.loaded(), 0.0);
  EXPECT_DOUBLE_EQ(c.largest_rise(), 0.0);
}

// A fragment whose inherited contact unloads before any cycle starts keeps no offset: its next
// impact counts in full.
TEST(LoadingCycle, InheritedOffsetEndsWithTheInheritedContact) {
  LoadingCycle c;
  c.inherit(50.0);
  EXPECT_EQ(c.update(50.0, 200.0, 0.1, true), Verdict::none);
  EXPECT_EQ(c.update(20.0, 200.0, 0.1, true), Verdict::none);  // unloading: nothing gained
  EXPECT_FALSE(c.loading());
  EXPECT_DOUBLE_EQ(c.inherited(), 20.0);  // the offset follows the contact down
  EXPECT_EQ(c.update(0.0, 200.0, 0.1, true), Verdict::none);  // free flight: no cycle ended
  EXPECT_DOUBLE_EQ(c.inherited(), 0.0);
  EXPECT_EQ(c.update(30.0, 200.0, 0.1, true), Verdict::none);
  EXPECT_DOUBLE_EQ(c.energy(), 30.0);
  EXPECT_EQ(c.update(250.0, 200.0, 0.1, true), Verdict::breaks);
  EXPECT_DOUBLE_EQ(c.energy(), 250.0);
}

// Partial unloading of the inherited contact lowers the offset: reloading from there counts.
TEST(LoadingCycle, ReloadingAfterPartialUnloadingCountsFromTheLowestLevel) {
  LoadingCycle c;
  c.inherit(100.0);
  c.update(100.0, 200.0, 0.1, true);
  c.update(40.0, 200.0, 0.1, true);
  EXPECT_EQ(c.update(140.0, 200.0, 0.1, true), Verdict::none);
  EXPECT_DOUBLE_EQ(c.energy(), 100.0);
  EXPECT_EQ(c.update(250.0, 200.0, 0.1, true), Verdict::breaks);  // 250 − 40 = 210 > 200
}

// A first cycle that never starts (energy always below e_min) ends nothing and damages nothing.
TEST(LoadingCycle, FirstCycleThatNeverStartsEndsNothing) {
  LoadingCycle c;
  for (double e : {0.01, 0.05, 0.09, 0.0}) EXPECT_EQ(c.update(e, 200.0, 0.1, true), Verdict::none);
  EXPECT_FALSE(c.loading());
  EXPECT_DOUBLE_EQ(c.peak(), 0.0);
}

}  // namespace
}  // namespace crush::tavares
