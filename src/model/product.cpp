#include "model/product.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace crush {
namespace {

constexpr double kEdgeTolerance = 1e-9;
constexpr double kMaxBins = 1e6;

// x / w, snapped to the nearest integer when within the edge tolerance.
double snapped_ratio(double x, double w) {
  const double r = x / w;
  const double nearest = std::round(r);
  return std::abs(r - nearest) <= kEdgeTolerance * std::max(1.0, nearest) ? nearest : r;
}

bool passes(double size_mm, double sieve_mm) {
  return size_mm <= sieve_mm * (1.0 + kEdgeTolerance);
}

std::size_t bin_index(const Piece &p, double bin_mm) {
  const double r = snapped_ratio(p.size_mm, bin_mm);
  const double k = p.fines ? std::ceil(r) - 1.0 : std::floor(r);
  return static_cast<std::size_t>(std::max(0.0, k));
}

}  // namespace

std::string to_string(SizeDefinition size) {
  return size == SizeDefinition::d_eq ? "d_eq" : "d_sieve";
}

SizeDefinition parse_size_definition(const std::string &text) {
  if (text == "d_eq") return SizeDefinition::d_eq;
  if (text == "d_sieve") return SizeDefinition::d_sieve;
  throw std::runtime_error("size definition '" + text + "' unknown; allowed: d_eq, d_sieve");
}

const std::vector<double> &standard_sieves_mm() {
  static const std::vector<double> sieves = {0.85, 1.18, 1.7, 2.36, 3.35, 4.75, 6.7, 9.5, 13.2, 19.0};
  return sieves;
}

std::vector<Piece> ledger_pieces(const Ledger &ledger, SizeDefinition size) {
  std::vector<Piece> pieces;
  pieces.reserve(ledger.rows.size());
  for (const LedgerRow &r : ledger.rows)
    pieces.push_back({1e3 * (size == SizeDefinition::d_eq ? r.d_eq : r.d_sieve), r.mass,
                      r.kind == LedgerKind::fines});
  return pieces;
}

double percent_passing(const std::vector<Piece> &pieces, double sieve_mm, double total_kg) {
  double mass = 0.0;
  for (const Piece &p : pieces)
    if (passes(p.size_mm, sieve_mm)) mass += p.mass_kg;
  return 100.0 * mass / total_kg;
}

std::vector<SievePassing> cumulative_points(const std::vector<Piece> &pieces, double total_kg) {
  std::vector<Piece> sorted = pieces;
  std::sort(sorted.begin(), sorted.end(),
            [](const Piece &a, const Piece &b) { return a.size_mm < b.size_mm; });
  std::vector<SievePassing> points;
  double mass = 0.0;
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    mass += sorted[i].mass_kg;
    if (i + 1 < sorted.size() && sorted[i + 1].size_mm == sorted[i].size_mm) continue;
    points.push_back({sorted[i].size_mm, 100.0 * mass / total_kg});
  }
  return points;
}

double interpolated_passing(const std::vector<Piece> &pieces, double x_mm, double total_kg) {
  std::vector<double> xs, ps;
  for (const SievePassing &p : cumulative_points(pieces, total_kg)) {
    xs.push_back(p.sieve_mm);
    ps.push_back(p.percent);
  }
  if (xs.empty() || !passes(xs.front(), x_mm)) return 0.0;
  if (passes(xs.back(), x_mm)) return ps.back();
  std::size_t lo = 0;
  while (passes(xs[lo + 1], x_mm)) ++lo;
  const std::size_t hi = lo + 1;
  if (passes(x_mm, xs[lo])) return ps[lo];  // on the point itself, within the edge tolerance
  const double f = std::log(x_mm / xs[lo]) / std::log(xs[hi] / xs[lo]);
  return ps[lo] + f * (ps[hi] - ps[lo]);
}

std::vector<SizeBin> size_bins(const std::vector<Piece> &pieces, double bin_mm, double total_kg) {
  if (!(bin_mm > 0.0) || !std::isfinite(bin_mm))
    throw std::runtime_error("bin width (--bin) = " + std::to_string(bin_mm) + " mm must be > 0");
  double largest = 0.0;
  for (const Piece &p : pieces) largest = std::max(largest, p.size_mm);
  if (largest / bin_mm > kMaxBins)
    throw std::runtime_error("bin width (--bin) = " + std::to_string(bin_mm) +
                             " mm gives more than 1e6 bins up to " + std::to_string(largest) +
                             " mm; use a wider bin");
  std::vector<SizeBin> bins;
  for (const Piece &p : pieces) {
    const std::size_t k = bin_index(p, bin_mm);
    if (k >= bins.size()) bins.resize(k + 1);
    bins[k].mass_kg += p.mass_kg;
    if (p.fines) bins[k].fines_mass_kg += p.mass_kg;
    else ++bins[k].count;
  }
  double cumulative = 0.0;
  for (std::size_t k = 0; k < bins.size(); ++k) {
    bins[k].lower_mm = k * bin_mm;
    bins[k].upper_mm = (k + 1) * bin_mm;
    bins[k].mass_percent = 100.0 * bins[k].mass_kg / total_kg;
    cumulative += bins[k].mass_kg;
    bins[k].passing_percent = 100.0 * cumulative / total_kg;
  }
  return bins;
}

ContinuousRun max_continuous_run(const std::vector<double> &bin_mass) {
  ContinuousRun best, current;
  for (std::size_t k = 0; k <= bin_mass.size(); ++k) {
    if (k < bin_mass.size() && bin_mass[k] > 0.0) {
      if (current.length == 0) current = {k, 0, 0.0};
      ++current.length;
      current.mass_kg += bin_mass[k];
      continue;
    }
    if (current.length > best.length ||
        (current.length == best.length && current.mass_kg > best.mass_kg))
      best = current;
    current = {};
  }
  return best;
}

Product compute_product(const Ledger &ledger, const ProductOptions &options) {
  for (double s : options.sieves_mm)
    if (!(s > 0.0) || !std::isfinite(s))
      throw std::runtime_error("sieve (--sieves) = " + std::to_string(s) + " mm must be > 0");
  Product out;
  out.size = options.size;
  out.bin_mm = options.bin_mm;
  out.feed_mass_kg = ledger.header.feed_mass;
  out.feed_size_mm = 1e3 * ledger.header.feed_size;
  out.e_dissipated = ledger.header.number("e_dissipated");

  const std::vector<Piece> pieces = ledger_pieces(ledger, options.size);
  // Percentages of the product mass: the rows' sum, equal to feed_mass within the ledger's 1e-9, so
  // that the distributions add up to 100 % and eta stays <= 1 to rounding.
  double total = 0.0;
  for (const Piece &p : pieces) total += p.mass_kg;
  double size_sum = 0.0;
  for (const Piece &p : pieces) {
    if (p.fines) {
      out.fines_mass_kg += p.mass_kg;
      continue;
    }
    ++out.count;
    size_sum += p.size_mm;
    out.largest_mm = std::max(out.largest_mm, p.size_mm);
  }
  out.mean_mm = out.count ? size_sum / out.count : 0.0;

  out.bins = size_bins(pieces, options.bin_mm, total);
  std::vector<double> sieves = options.sieves_mm;
  std::sort(sieves.begin(), sieves.end());
  sieves.erase(std::unique(sieves.begin(), sieves.end()), sieves.end());
  for (double s : sieves) out.passing.push_back({s, percent_passing(pieces, s, total)});

  out.curve = cumulative_points(pieces, total);
  out.t10_size_mm = out.feed_size_mm / 10.0;
  out.t10_percent = interpolated_passing(pieces, out.t10_size_mm, total);

  std::vector<double> bin_mass;
  for (const SizeBin &b : out.bins) bin_mass.push_back(b.mass_kg);
  out.eta_run = max_continuous_run(bin_mass);
  out.eta = out.eta_run.mass_kg / total;
  return out;
}

}  // namespace crush
