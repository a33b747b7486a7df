#include "model/stream_feed.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <stdexcept>

#include "model/arguments.h"
#include "model/body_random.h"
#include "model/text.h"

namespace crush::stream {

double rate_kg_per_s(const std::string &keyword, const std::string &value, const std::string &unit) {
  if (unit != "kg/s" && unit != "t/h")
    throw std::invalid_argument("keyword " + keyword + "_unit: '" + unit + "' is not allowed; allowed are kg/s, t/h");
  const double rate = args::real(keyword, value, args::Range::above(0.0), unit);
  return unit == "t/h" ? rate / 3.6 : rate;  // 1 t/h = 1000 kg / 3600 s
}

std::vector<MixEntry> parse_mix(const std::string &keyword, const std::string &text, double lo, double hi,
                                bool integers, const std::string &unit) {
  const std::string what = integers ? "integers " + number_text(lo) + " to " + number_text(hi)
                                    : number_text(lo, 6) + " to " + number_text(hi, 6) + " " + unit;
  const std::string form = "VALUE:FRACTION,... (mass fractions > 0 adding up to 1; VALUE " + what + ", each once)";
  const auto refuse = [&](const std::string &why) -> std::invalid_argument {
    return std::invalid_argument("keyword " + keyword + ": '" + text + "' is not allowed: " + why + "; allowed is " + form);
  };
  std::vector<MixEntry> mix;
  std::set<double> seen;
  std::stringstream items(text);
  std::string item;
  double sum = 0.0;
  while (std::getline(items, item, ',')) {
    const std::size_t colon = item.find(':');
    const std::string value_text = item.substr(0, colon);
    const std::string fraction_text = colon == std::string::npos ? "1" : item.substr(colon + 1);
    MixEntry entry;
    try {
      entry.value = args::real(keyword, value_text, args::Range::any(), unit);
      entry.fraction = args::real(keyword, fraction_text, args::Range::any());
    } catch (const std::invalid_argument &) {
      throw refuse("entry '" + item + "' is not VALUE:FRACTION");
    }
    if (entry.value < lo || entry.value > hi || (integers && entry.value != std::floor(entry.value)))
      throw refuse("entry '" + item + "': " + value_text + " is not one of " + what);
    if (!(entry.fraction > 0.0)) throw refuse("entry '" + item + "': the fraction " + fraction_text + " is not > 0");
    if (!seen.insert(entry.value).second) throw refuse(number_text(entry.value, 6) + " appears twice");
    sum += entry.fraction;
    mix.push_back(entry);
  }
  if (mix.empty() || text.back() == ',') throw refuse("an empty entry");
  if (std::abs(sum - 1.0) > 1e-3) throw refuse("the fractions add up to " + number_text(sum, 6));
  for (MixEntry &entry : mix) entry.fraction /= sum;
  return mix;
}

FeedMix::FeedMix(std::vector<FeedClass> classes) : classes_(std::move(classes)) {
  if (classes_.empty()) throw std::invalid_argument("the feed mix has no class");
  double total = 0.0;
  for (const FeedClass &c : classes_) {
    if (!(c.mass > 0.0) || !(c.mass_fraction > 0.0))
      throw std::invalid_argument("a feed class needs a mass > 0 and a mass fraction > 0");
    total += c.mass_fraction / c.mass;
    cumulative_.push_back(total);
  }
  for (double &p : cumulative_) p /= total;
  cumulative_.back() = 1.0;
}

double FeedMix::mean_mass() const {
  double mass = 0.0, previous = 0.0;
  for (std::size_t i = 0; i < classes_.size(); ++i) {
    mass += (cumulative_[i] - previous) * classes_[i].mass;
    previous = cumulative_[i];
  }
  return mass;
}

FeedDraw FeedMix::draw(std::uint64_t seed, long long k, int attempt, double radius, double height) const {
  FeedDraw d;
  BodyRng klass(seed, static_cast<std::uint64_t>(k), 0, RandomStream::feed);
  const double u = klass.uniform();
  d.klass = static_cast<std::size_t>(std::lower_bound(cumulative_.begin(), cumulative_.end(), u) - cumulative_.begin());
  d.klass = std::min(d.klass, classes_.size() - 1);
  BodyRng place(seed, static_cast<std::uint64_t>(k), static_cast<std::uint64_t>(attempt) + 1, RandomStream::feed);
  const double r = radius * std::sqrt(place.uniform()), angle = 2.0 * M_PI * place.uniform();
  d.offset = Eigen::Vector3d(r * std::cos(angle), r * std::sin(angle), height * place.uniform());
  const double u1 = place.uniform(), u2 = place.uniform(), u3 = place.uniform();  // Shoemake
  d.orientation = Eigen::Quaterniond(std::sqrt(1 - u1) * std::sin(2 * M_PI * u2), std::sqrt(1 - u1) * std::cos(2 * M_PI * u2),
                                     std::sqrt(u1) * std::sin(2 * M_PI * u3), std::sqrt(u1) * std::cos(2 * M_PI * u3));
  return d;
}

double fall_time(double distance, double v0, double g) {
  if (g <= 0.0) return distance / v0;
  return (-v0 + std::sqrt(v0 * v0 + 2.0 * g * distance)) / g;
}

}  // namespace crush::stream
