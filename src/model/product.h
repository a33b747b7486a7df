// Product measures of docs/model.md §7 from the rows of a ledger: number and mass distributions per
// size bin, cumulative mass % passing at sieves, t10 relative to the feed size, largest fragment,
// number and mean size of fragments, and η (the maximum continuous crushing degree).
//
// Rules (all sizes in mm, masses in kg, percentages of the product mass = the sum of the rows,
// which the ledger reader holds equal to feed_mass within 1e-9):
// - A piece is a ledger row; its size is d_eq or d_sieve (SizeDefinition). Body rows are fragments;
//   fines rows are unresolved fines of upper size d and enter only mass measures.
// - Bins of width w from 0: bin k is [k·w, (k+1)·w) for a body; a fines row of upper size d lies in
//   the bin whose range reaches d from below, i.e. (k·w, (k+1)·w] with (k+1)·w >= d.
// - Passing at sieve s: mass of bodies with size <= s plus fines rows with upper size d <= s. A body's
//   sieve size is the smallest aperture it passes, so a body of d_sieve = s passes sieve s.
// - t10 = P(feed_size/10) where P is the cumulative passing curve through the points
//   (x_i, passing at x_i) over the distinct piece sizes x_i, interpolated linearly in log size;
//   P = 0 below the smallest size and 100 at and above the largest.
// - η: the occupied bins (mass > 0, fines included) split into runs of consecutive occupied bins; the
//   longest run wins, on equal length the one with more mass, then the finer one; η = its mass /
//   product mass. By this definition an unbroken particle (one occupied bin) has η = 1.
// - count, mean and largest are over bodies only (0 when there are none).
// - Sizes within 1e-9 (relative) of a bin edge or sieve are taken as lying on it.
#ifndef CRUSH_MODEL_PRODUCT_H
#define CRUSH_MODEL_PRODUCT_H

#include "model/ledger.h"

#include <optional>
#include <string>
#include <vector>

namespace crush {

enum class SizeDefinition { d_eq, d_sieve };

std::string to_string(SizeDefinition size);
// "d_eq" or "d_sieve"; anything else throws naming the value and the allowed ones.
SizeDefinition parse_size_definition(const std::string &text);

// The standard sieve series of the issue, mm: 0.85, 1.18, 1.7, 2.36, 3.35, 4.75, 6.7, 9.5, 13.2, 19.
const std::vector<double> &standard_sieves_mm();

struct ProductOptions {
  SizeDefinition size = SizeDefinition::d_eq;
  double bin_mm = 1.0;  // width of the distribution and η bins
  std::vector<double> sieves_mm = standard_sieves_mm();
  // Where the first impact is looked for (docs/model.md §7.7), m from the z axis, instead of each
  // ledger header's impact_radius.
  std::optional<double> impact_radius;
};

struct Piece {
  double size_mm = 0.0;
  double mass_kg = 0.0;
  bool fines = false;
};

struct SizeBin {
  double lower_mm = 0.0, upper_mm = 0.0;
  int count = 0;             // bodies in the bin
  double mass_kg = 0.0;      // bodies and fines
  double fines_mass_kg = 0.0;
  double mass_percent = 0.0;
  double passing_percent = 0.0;  // cumulative mass % in this bin and all finer ones
};

struct SievePassing {
  double sieve_mm = 0.0;
  double percent = 0.0;
};

// A run of consecutive occupied bins: bins [first, first + length).
struct ContinuousRun {
  std::size_t first = 0, length = 0;
  double mass_kg = 0.0;
};

struct Product {
  SizeDefinition size = SizeDefinition::d_eq;
  double bin_mm = 1.0;
  double feed_mass_kg = 0.0, feed_size_mm = 0.0;
  int count = 0;
  double largest_mm = 0.0, mean_mm = 0.0;
  double fines_mass_kg = 0.0;
  std::vector<SizeBin> bins;  // from 0 up to the bin of the largest piece
  std::vector<SievePassing> passing;
  std::vector<SievePassing> curve;  // points (x_i, passing at x_i) of the cumulative curve
  double t10_size_mm = 0.0, t10_percent = 0.0;
  double eta = 0.0;
  ContinuousRun eta_run;
  std::optional<double> e_dissipated;  // J/kg, when the run wrote it
};

std::vector<Piece> ledger_pieces(const Ledger &ledger, SizeDefinition size);

// Mass % of total_kg passing sieve_mm (see the rules above).
double percent_passing(const std::vector<Piece> &pieces, double sieve_mm, double total_kg);

// The points (x_i, % passing x_i) over the distinct piece sizes, ascending.
std::vector<SievePassing> cumulative_points(const std::vector<Piece> &pieces, double total_kg);

// The log-interpolated cumulative passing curve P(x) (see the rules above), in %.
double interpolated_passing(const std::vector<Piece> &pieces, double x_mm, double total_kg);

// Per-bin masses and counts of bins of width bin_mm from 0.
std::vector<SizeBin> size_bins(const std::vector<Piece> &pieces, double bin_mm, double total_kg);

// The maximum continuous interval of docs/model.md §7.4 over per-bin masses.
ContinuousRun max_continuous_run(const std::vector<double> &bin_mass);

Product compute_product(const Ledger &ledger, const ProductOptions &options);

}  // namespace crush

#endif
