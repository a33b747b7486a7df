#include "model/arguments.h"

#include <algorithm>

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <utility>

#include "model/text.h"

namespace crush::args {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

std::string readable(double value) { return number_text(value, 6); }

std::string with_unit(const std::string &text, const std::string &unit) {
  return unit.empty() ? text : text + " " + unit;
}

std::string list_text(const std::vector<std::string> &words) {
  std::string text;
  for (std::size_t i = 0; i < words.size(); ++i) text += (i ? ", " : "") + words[i];
  return text;
}

[[noreturn]] void refuse(const std::string &keyword, const std::string &what, const std::string &allowed) {
  throw std::invalid_argument("keyword " + keyword + ": " + what + "; allowed " + allowed);
}

// "a number ..." for the not-a-number message: "a number > 0 m", "a number from 0 to 1".
std::string number_allowed(const Range &range, const std::string &unit) {
  const bool bounded = std::isfinite(range.lo) || std::isfinite(range.hi);
  if (!bounded) return "is " + range.text(unit);
  const bool closed = std::isfinite(range.lo) && std::isfinite(range.hi) && !range.lo_open && !range.hi_open;
  return std::string("is a number ") + (closed ? "from " : "") + range.text(unit);
}

std::string integer_allowed(long long lo, long long hi) {
  if (hi == LLONG_MAX) return "is an integer >= " + std::to_string(lo);
  return "is an integer from " + std::to_string(lo) + " to " + std::to_string(hi);
}

}  // namespace

Range Range::at_least(double x) { return {x, kInfinity, false, true}; }
Range Range::above(double x) { return {x, kInfinity, true, true}; }
Range Range::between(double lo, double hi) { return {lo, hi, false, false}; }
Range Range::open(double lo, double hi) { return {lo, hi, true, true}; }
Range Range::any() { return {-kInfinity, kInfinity, true, true}; }

bool Range::contains(double x) const {
  const bool above_lo = lo_open ? x > lo : x >= lo;
  const bool below_hi = hi_open ? x < hi : x <= hi;
  return above_lo && below_hi;
}

std::string Range::text(const std::string &unit) const {
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  if (!has_lo && !has_hi) return unit.empty() ? "any number" : "any number (" + unit + ")";
  if (!has_hi) return with_unit((lo_open ? "> " : ">= ") + readable(lo), unit);
  if (!has_lo) return with_unit((hi_open ? "< " : "<= ") + readable(hi), unit);
  if (!lo_open && !hi_open) return with_unit(readable(lo) + " to " + readable(hi), unit);
  return with_unit(std::string("in ") + (lo_open ? "(" : "[") + readable(lo) + ", " + readable(hi) +
                       (hi_open ? ")" : "]"),
                   unit);
}

std::optional<double> parse_real(const std::string &text) {
  if (text.empty() || std::isspace(static_cast<unsigned char>(text[0]))) return std::nullopt;
  const char *begin = text.c_str();
  char *end = nullptr;
  const double value = std::strtod(begin, &end);
  if (end != begin + text.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::optional<long long> parse_integer(const std::string &text) {
  if (text.empty() || std::isspace(static_cast<unsigned char>(text[0]))) return std::nullopt;
  const char *begin = text.c_str();
  char *end = nullptr;
  errno = 0;
  const long long value = std::strtoll(begin, &end, 10);
  if (end != begin + text.size() || errno == ERANGE) return std::nullopt;
  return value;
}

double real(const std::string &keyword, const std::string &text, const Range &allowed, const std::string &unit) {
  const std::optional<double> value = parse_real(text);
  if (!value) refuse(keyword, "'" + text + "' is not a number", number_allowed(allowed, unit));
  if (!allowed.contains(*value)) refuse(keyword, text + " is not allowed", "is " + allowed.text(unit));
  return *value;
}

long long integer(const std::string &keyword, const std::string &text, long long lo, long long hi) {
  const std::optional<long long> value = parse_integer(text);
  if (!value) refuse(keyword, "'" + text + "' is not an integer", integer_allowed(lo, hi));
  if (*value < lo || *value > hi) refuse(keyword, text + " is not allowed", integer_allowed(lo, hi));
  return *value;
}

bool yes_no(const std::string &keyword, const std::string &text) {
  return choice(keyword, text, {"yes", "no"}) == "yes";
}

std::string choice(const std::string &keyword, const std::string &text, const std::vector<std::string> &allowed) {
  for (const std::string &word : allowed)
    if (text == word) return text;
  refuse(keyword, "'" + text + "' is not allowed", (allowed.size() == 1 ? "is " : "are ") + list_text(allowed));
}

std::string unknown_keyword(const std::string &keyword, const std::vector<std::string> &allowed) {
  return "unknown keyword " + keyword + "; allowed are " + list_text(allowed);
}

KeywordArgs::KeywordArgs(std::vector<std::string> words, std::vector<std::string> repeatable)
    : words_(std::move(words)), repeatable_(std::move(repeatable)) {}

bool KeywordArgs::done() const { return at_ >= words_.size(); }

const std::string &KeywordArgs::keyword() const {
  if (done()) throw std::logic_error("KeywordArgs: no keyword left");
  return words_[at_];
}

void KeywordArgs::need(int nvalues) const {
  if (at_ + nvalues >= words_.size())
    throw std::invalid_argument("keyword " + keyword() + " needs " + std::to_string(nvalues) +
                                (nvalues == 1 ? " value" : " values"));
}

const std::string &KeywordArgs::value(int k) const {
  need(k + 1);
  return words_[at_ + 1 + k];
}

void KeywordArgs::next(int nvalues) {
  need(nvalues);
  seen_.push_back(words_[at_]);
  at_ += 1 + nvalues;
  if (done()) return;
  const auto has = [](const std::vector<std::string> &list, const std::string &word) {
    return std::find(list.begin(), list.end(), word) != list.end();
  };
  if (has(seen_, words_[at_]) && !has(repeatable_, words_[at_]))
    throw std::invalid_argument("keyword " + words_[at_] + " given twice; give it once");
}

}  // namespace crush::args
