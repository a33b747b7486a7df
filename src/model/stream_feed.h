// The feed of the stream scene (docs/model.md §6.3): a mass flow rate, a mix of particle classes
// (shape × nominal size, each list with mass fractions), and what the k-th fed particle is and
// where it may start. Every draw is a pure function of (seed, k, attempt), so a stream is the same
// on any number of ranks and goes on unchanged after a restart.
#ifndef CRUSH_MODEL_STREAM_FEED_H
#define CRUSH_MODEL_STREAM_FEED_H

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

namespace crush::stream {

// Feed rate in kg/s from a value and its unit "kg/s" or "t/h"; refuses anything else (naming
// keyword, value and what is allowed).
double rate_kg_per_s(const std::string &keyword, const std::string &value, const std::string &unit);

// One entry of a mix list "A:w,B:w,...": the value (a shape number or a size in mm) and its mass
// fraction.
struct MixEntry {
  double value = 0.0;
  double fraction = 0.0;
};
// Parses "5:0.5,7:0.5" (a single value may stand alone: "7" is "7:1"). Values must lie in
// [lo, hi] (integers if `integers`), each once; fractions > 0 adding up to 1 within 1e-3 (they are
// then scaled to add up to exactly 1). Errors name the keyword, the text and what is allowed.
std::vector<MixEntry> parse_mix(const std::string &keyword, const std::string &text, double lo, double hi,
                                bool integers, const std::string &unit);

// A particle class of the feed: one shape at one size.
struct FeedClass {
  int shape = 0;            // docs/model.md §4 shape number
  double size_mm = 0.0;     // nominal size; the shape's file is at the nominal 20 mm
  double mass = 0.0;        // kg of one particle
  double mass_fraction = 0.0;
};

// Where and how the k-th particle starts: its class, its reference point in the insertion zone
// (relative to the zone's axis point at its bottom) and its orientation.
struct FeedDraw {
  std::size_t klass = 0;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};

class FeedMix {
 public:
  FeedMix() = default;
  // classes: every shape × size of the two mix lists, mass fraction the product of theirs.
  explicit FeedMix(std::vector<FeedClass> classes);
  const std::vector<FeedClass> &classes() const { return classes_; }
  // Mean mass of a fed particle (kg): the classes drawn by number so that the mass fed follows the
  // mass fractions (number probability ∝ fraction / mass).
  double mean_mass() const;
  // The class of the k-th particle (attempt 0 of its draws) and, for placement attempt a, a
  // uniform point in the vertical cylinder of radius `radius` and height `height` and a uniform
  // orientation (Shoemake).
  FeedDraw draw(std::uint64_t seed, long long k, int attempt, double radius, double height) const;

 private:
  std::vector<FeedClass> classes_;
  std::vector<double> cumulative_;  // number probabilities, cumulative
};

// Time (s) a body starting at speed v0 downwards needs to fall `distance` under gravity g.
double fall_time(double distance, double v0, double g);

}  // namespace crush::stream

#endif
