// Arguments of our LIGGGHTS styles and tools: strict conversion of one keyword's value text to a
// typed value with its allowed range, and a walker over `keyword value...` lists. parse_real and
// parse_integer are the one strict number check of the project: the decks' keywords, the tools'
// options and every table reader (src/model/csv.h) use them. Every refusal throws
// std::invalid_argument with a message naming the keyword, the value as given and what is allowed,
// e.g. "keyword min_size: 0 is not allowed; allowed is > 0 m"; the style prefixes its own name.
#ifndef CRUSH_MODEL_ARGUMENTS_H
#define CRUSH_MODEL_ARGUMENTS_H

#include <climits>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace crush::args {

// The numbers a real-valued keyword allows: lo..hi, each end open or closed; an infinite end is
// no bound.
struct Range {
  double lo, hi;
  bool lo_open, hi_open;

  static Range at_least(double x);               // [x, ∞)
  static Range above(double x);                  // (x, ∞)
  static Range between(double lo, double hi);    // [lo, hi]
  static Range open(double lo, double hi);       // (lo, hi)
  static Range any();                            // every finite number

  bool contains(double x) const;
  // What is allowed, in words: "> 0 m", ">= 1", "0 to 1", "in (0, 1]", "any number".
  std::string text(const std::string &unit = "") const;
};

// The whole text as a finite number (strtod's forms), or nothing: "", " 1" (leading space),
// "0.5abc", "nan", "inf" and overflowing values are refused.
std::optional<double> parse_real(const std::string &text);

// The whole text as a decimal integer, or nothing ("", " 1", "2.5", out of range refused).
std::optional<long long> parse_integer(const std::string &text);

// The whole text is a finite number inside `allowed` ("0.5abc", "", "nan", "inf" are refused).
double real(const std::string &keyword, const std::string &text, const Range &allowed,
            const std::string &unit = "");

// The whole text is a decimal integer in lo..hi.
long long integer(const std::string &keyword, const std::string &text, long long lo,
                  long long hi = LLONG_MAX);

// "yes" → true, "no" → false.
bool yes_no(const std::string &keyword, const std::string &text);

// text, if it is one of `allowed`.
std::string choice(const std::string &keyword, const std::string &text,
                   const std::vector<std::string> &allowed);

// "unknown keyword K; allowed are a, b, c"
std::string unknown_keyword(const std::string &keyword, const std::vector<std::string> &allowed);

// Walks a list `keyword value... keyword value...`:
//   for (KeywordArgs a(words); !a.done();) {
//     if (a.keyword() == "dt_fraction") { x = real(a.keyword(), a.value(), ...); a.next(1); } ...
//   }
// A keyword given twice is refused ("keyword K given twice; give it once") unless it is one of
// `repeatable` (e.g. crush/output's dump).
class KeywordArgs {
 public:
  explicit KeywordArgs(std::vector<std::string> words, std::vector<std::string> repeatable = {});

  bool done() const;
  // The keyword at the current position.
  const std::string &keyword() const;
  // Its k-th value (from 0); throws "keyword K needs N value(s)" (N = k + 1) when it is missing.
  const std::string &value(int k = 0) const;
  // Throws "keyword K needs N value(s)" unless the keyword has N values after it.
  void need(int nvalues) const;
  // On to the next keyword, past this one and its nvalues values (checked, as need()).
  void next(int nvalues);

 private:
  std::vector<std::string> words_, repeatable_, seen_;
  std::size_t at_ = 0;
};

}  // namespace crush::args

#endif
