// Tests of crush::args: strict numbers, ranges and their text, integers, yes/no, choices, and the
// keyword walker, with the messages a deck's author reads.
#include "model/arguments.h"

#include <gtest/gtest.h>

#include <cfloat>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace crush::args {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The message of the std::invalid_argument `call` throws ("" if it throws none).
template <class Call>
std::string message_of(Call call) {
  try {
    call();
  } catch (const std::invalid_argument &e) {
    return e.what();
  }
  return "";
}

TEST(Range, TextOfEachKind) {
  EXPECT_EQ(Range::above(0).text("m"), "> 0 m");
  EXPECT_EQ(Range::at_least(1).text(), ">= 1");
  EXPECT_EQ(Range::between(0, 1).text(), "0 to 1");
  EXPECT_EQ(Range::open(0, 1).text(), "in (0, 1)");
  EXPECT_EQ((Range{0, 1, true, false}).text(), "in (0, 1]");
  EXPECT_EQ((Range{0, 1, false, true}).text("s"), "in [0, 1) s");
  EXPECT_EQ((Range{-kInf, 5, true, false}).text(), "<= 5");
  EXPECT_EQ((Range{-kInf, 5, true, true}).text(), "< 5");
  EXPECT_EQ(Range::any().text(), "any number");
  EXPECT_EQ(Range::any().text("Pa"), "any number (Pa)");
}

TEST(Range, InfiniteBoundPrintsNoBound) {
  EXPECT_EQ(Range::between(0, kInf).text(), ">= 0");
  EXPECT_EQ(Range::between(-kInf, 2).text(), "<= 2");
  EXPECT_EQ(Range::between(-kInf, kInf).text(), "any number");
}

TEST(Range, BoundsPrintedReadably) {
  EXPECT_EQ(Range::at_least(DBL_MAX).text(), ">= 1.79769e+308");
  EXPECT_EQ(Range::between(0, 0.999999).text(), "0 to 0.999999");
  EXPECT_EQ(Range::above(1.0 / 3.0).text(), "> 0.333333");
}

TEST(Range, ContainsRespectsOpenAndClosedEnds) {
  EXPECT_TRUE(Range::between(0, 1).contains(0));
  EXPECT_TRUE(Range::between(0, 1).contains(1));
  EXPECT_FALSE(Range::open(0, 1).contains(0));
  EXPECT_FALSE(Range::open(0, 1).contains(1));
  EXPECT_TRUE(Range::open(0, 1).contains(0.5));
  EXPECT_FALSE(Range::above(0).contains(0));
  EXPECT_TRUE(Range::at_least(0).contains(0));
  EXPECT_TRUE(Range::any().contains(-1e300));
  EXPECT_FALSE(Range::between(0, 1).contains(1.0000001));
}

TEST(Real, AcceptsWholeFiniteNumbers) {
  EXPECT_EQ(real("k", "0.5", Range::any()), 0.5);
  EXPECT_EQ(real("k", "-2e3", Range::any()), -2000.0);
  EXPECT_EQ(real("k", "1.54e10", Range::above(0)), 1.54e10);
  EXPECT_EQ(real("k", "+3", Range::any()), 3.0);
  EXPECT_EQ(real("k", "1", Range::between(0, 1)), 1.0);
}

TEST(Real, RefusesTextThatIsNotWhollyAFiniteNumber) {
  for (const char *text : {"0.5abc", "", "nan", "NaN", "inf", "-inf", "infinity", "1e400", " 1", "1 ",
                           "abc", "1,5", "--1"})
    EXPECT_NE(message_of([&] { real("k", text, Range::any()); }).find("is not a number"), std::string::npos)
        << "'" << text << "'";
}

TEST(Real, NotANumberMessageNamesKeywordValueAndRange) {
  EXPECT_EQ(message_of([] { real("dt_fraction", "0.1abc", Range{0, 0.2, true, false}); }),
            "keyword dt_fraction: '0.1abc' is not a number; allowed is a number in (0, 0.2]");
  EXPECT_EQ(message_of([] { real("min_size", "", Range::above(0), "m"); }),
            "keyword min_size: '' is not a number; allowed is a number > 0 m");
  EXPECT_EQ(message_of([] { real("lag", "x", Range::between(0, 1)); }),
            "keyword lag: 'x' is not a number; allowed is a number from 0 to 1");
  EXPECT_EQ(message_of([] { real("origin", "y", Range::any(), "m"); }),
            "keyword origin: 'y' is not a number; allowed is any number (m)");
}

TEST(Real, OutOfRangeMessageNamesKeywordValueAndRange) {
  EXPECT_EQ(message_of([] { real("min_size", "0", Range::above(0), "m"); }),
            "keyword min_size: 0 is not allowed; allowed is > 0 m");
  EXPECT_EQ(message_of([] { real("dt_fraction", "2", Range{0, 1, true, false}); }),
            "keyword dt_fraction: 2 is not allowed; allowed is in (0, 1]");
  EXPECT_EQ(message_of([] { real("lag", "1.5", Range::between(0, 1)); }),
            "keyword lag: 1.5 is not allowed; allowed is 0 to 1");
  EXPECT_EQ(message_of([] { real("margin", "-1e-3", Range::at_least(0), "m"); }),
            "keyword margin: -1e-3 is not allowed; allowed is >= 0 m");
}

TEST(Integer, AcceptsWholeIntegersInRange) {
  EXPECT_EQ(integer("k", "7", 1), 7);
  EXPECT_EQ(integer("k", "-3", -5, 5), -3);
  EXPECT_EQ(integer("k", "9223372036854775807", 0), LLONG_MAX);
  EXPECT_EQ(integer("k", "10", 1, 10), 10);
}

TEST(Integer, RefusesNonIntegers) {
  for (const char *text : {"1.5", "1e3", "", "3abc", " 3", "abc", "99999999999999999999"})
    EXPECT_EQ(message_of([&] { integer("spheres", text, 1); }),
              std::string("keyword spheres: '") + text + "' is not an integer; allowed is an integer >= 1")
        << "'" << text << "'";
}

TEST(Integer, RefusesOutOfRange) {
  EXPECT_EQ(message_of([] { integer("spheres", "0", 1); }),
            "keyword spheres: 0 is not allowed; allowed is an integer >= 1");
  EXPECT_EQ(message_of([] { integer("every", "11", 1, 10); }),
            "keyword every: 11 is not allowed; allowed is an integer from 1 to 10");
}

TEST(YesNo, ReadsYesAndNoOnly) {
  EXPECT_TRUE(yes_no("pause", "yes"));
  EXPECT_FALSE(yes_no("pause", "no"));
  EXPECT_EQ(message_of([] { yes_no("pause", "Yes"); }),
            "keyword pause: 'Yes' is not allowed; allowed are yes, no");
}

TEST(Choice, ReturnsAnAllowedWordAndNamesTheOthers) {
  const std::vector<std::string> actions{"warn", "error", "none", "adapt"};
  EXPECT_EQ(choice("dt_action", "adapt", actions), "adapt");
  EXPECT_EQ(message_of([&] { choice("dt_action", "loud", actions); }),
            "keyword dt_action: 'loud' is not allowed; allowed are warn, error, none, adapt");
}

TEST(UnknownKeyword, NamesItAndTheAllowed) {
  EXPECT_EQ(unknown_keyword("colour", {"dt_fraction", "dt_action"}),
            "unknown keyword colour; allowed are dt_fraction, dt_action");
}

TEST(KeywordArgs, WalksKeywordsAndTheirValues) {
  KeywordArgs a({"origin", "1", "2", "3", "pause", "yes", "mesh", "rotor"});
  std::vector<std::string> seen;
  while (!a.done()) {
    const std::string key = a.keyword();
    seen.push_back(key);
    if (key == "origin") {
      EXPECT_EQ(a.value(0), "1");
      EXPECT_EQ(a.value(2), "3");
      a.next(3);
    } else {
      seen.push_back(a.value());
      a.next(1);
    }
  }
  EXPECT_EQ(seen, (std::vector<std::string>{"origin", "pause", "yes", "mesh", "rotor"}));
}

TEST(KeywordArgs, MissingValuesAreNamed) {
  KeywordArgs a({"dt_action", "warn", "dt_fraction"});
  a.next(1);
  EXPECT_EQ(a.keyword(), "dt_fraction");
  EXPECT_EQ(message_of([&] { a.value(); }), "keyword dt_fraction needs 1 value");
  KeywordArgs b({"origin", "1", "2"});
  EXPECT_EQ(message_of([&] { b.need(3); }), "keyword origin needs 3 values");
  EXPECT_EQ(message_of([&] { b.next(3); }), "keyword origin needs 3 values");
  EXPECT_EQ(b.value(1), "2");
  EXPECT_EQ(message_of([&] { b.value(2); }), "keyword origin needs 3 values");
}

TEST(KeywordArgs, EmptyListIsDone) {
  KeywordArgs a({});
  EXPECT_TRUE(a.done());
}

// "seed 1 seed 2" would otherwise run with seed 2 and say nothing about the 1.
TEST(KeywordArgs, AKeywordGivenTwiceIsRefusedUnlessRepeatable) {
  KeywordArgs a({"seed", "1", "min_size", "0.001", "seed", "2"});
  a.next(1);
  EXPECT_EQ(message_of([&] { a.next(1); }), "keyword seed given twice; give it once");
  KeywordArgs b({"label", "rpm", "1000", "label", "shape", "7"}, {"label"});
  b.next(2);
  EXPECT_EQ(b.keyword(), "label");
  b.next(2);
  EXPECT_TRUE(b.done());
}

}  // namespace
}  // namespace crush::args
