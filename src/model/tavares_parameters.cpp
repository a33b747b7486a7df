#include "model/tavares_parameters.h"
#include "model/text.h"

#include <cmath>
#include <set>
#include <sstream>
#include <stdexcept>

namespace crush::tavares {
namespace {

std::string number(double value) { return number_text(value, 12); }

[[noreturn]] void reject(const std::string &keyword, double value, const std::string &allowed) {
  throw std::invalid_argument("tavares: " + keyword + " = " + number(value) + " is not allowed; " +
                              keyword + " must be " + allowed);
}

// The comparisons are written so that NaN fails them.
void require_positive(const std::string &keyword, double value) {
  if (!(value > 0.0) || !std::isfinite(value)) reject(keyword, value, "finite and > 0");
}

void require_non_negative(const std::string &keyword, double value) {
  if (!(value >= 0.0) || !std::isfinite(value)) reject(keyword, value, "finite and >= 0");
}

}  // namespace

void validate_beta_table(const std::vector<BetaRow> &table) {
  if (table.empty())
    throw std::invalid_argument(
        "tavares: progeny beta needs a beta table of rows 'n alpha beta' (none given)");
  std::set<double> seen;
  for (size_t i = 0; i < table.size(); ++i) {
    const BetaRow &row = table[i];
    const std::string where = "tavares: beta table row " + std::to_string(i + 1) + " (n " +
                              number(row.n) + ", alpha " + number(row.alpha) + ", beta " +
                              number(row.beta) + "): ";
    if (!(row.n > 1.0) || !std::isfinite(row.n))
      throw std::invalid_argument(where + "n must be finite and > 1 (t_n is the % finer than L/n)");
    if (!(row.alpha > 0.0) || !std::isfinite(row.alpha))
      throw std::invalid_argument(where + "alpha must be finite and > 0");
    if (!(row.beta > 0.0) || !std::isfinite(row.beta))
      throw std::invalid_argument(where + "beta must be finite and > 0");
    if (!seen.insert(row.n).second)
      throw std::invalid_argument(where + "n appears twice; each n may appear once");
  }
}

void Parameters::validate() const {
  require_positive("e_inf", e_inf);
  require_non_negative("d0", d0);
  require_non_negative("phi", phi);
  require_positive("sigma2", sigma2);
  if (!(emax_ratio > 1.0) || !std::isfinite(emax_ratio))
    reject("emax_ratio", emax_ratio, "finite and > 1 (Emax above E50)");
  require_positive("gamma", gamma);
  if (!(A > 0.0 && A <= 100.0)) reject("A", A, "in (0, 100] (a mass percentage)");
  require_positive("b_prime", b_prime);
  require_non_negative("e_min", e_min);
  require_positive("min_size", min_size);
  if (progeny == ProgenyFamily::beta) validate_beta_table(beta_table);
}

std::vector<BetaRow> parse_beta_table(const std::string &text, const std::string &source) {
  std::vector<BetaRow> table;
  std::istringstream lines(text);
  std::string line;
  int line_number = 0;
  while (std::getline(lines, line)) {
    ++line_number;
    line = line.substr(0, line.find('#'));
    std::istringstream rows(line);
    std::string row_text;
    while (std::getline(rows, row_text, ';')) {
      if (row_text.find_first_not_of(" \t\r") == std::string::npos) continue;
      std::istringstream words(row_text);
      BetaRow row{};
      std::string extra;
      if (!(words >> row.n >> row.alpha >> row.beta) || (words >> extra))
        throw std::invalid_argument("tavares: " + source + ":" + std::to_string(line_number) +
                                    ": beta table row '" + row_text +
                                    "' must be three numbers 'n alpha beta'");
      table.push_back(row);
    }
  }
  validate_beta_table(table);
  return table;
}

T10Normalisation parse_t10_normalisation(const std::string &word) {
  if (word == "e50b") return T10Normalisation::e50b;
  if (word == "fracture") return T10Normalisation::fracture;
  if (word == "dimensional") return T10Normalisation::dimensional;
  throw std::invalid_argument("tavares: t10_norm = '" + word +
                              "' is not allowed; t10_norm must be e50b, fracture or dimensional");
}

ProgenyFamily parse_progeny_family(const std::string &word) {
  if (word == "linear") return ProgenyFamily::linear;
  if (word == "gaudin-schumann") return ProgenyFamily::gaudin_schumann;
  if (word == "beta") return ProgenyFamily::beta;
  throw std::invalid_argument("tavares: progeny = '" + word +
                              "' is not allowed; progeny must be linear, gaudin-schumann or beta");
}

std::string to_string(T10Normalisation normalisation) {
  switch (normalisation) {
    case T10Normalisation::e50b: return "e50b";
    case T10Normalisation::fracture: return "fracture";
    default: return "dimensional";
  }
}

std::string to_string(ProgenyFamily family) {
  switch (family) {
    case ProgenyFamily::linear:
      return "linear";
    case ProgenyFamily::gaudin_schumann:
      return "gaudin-schumann";
    case ProgenyFamily::beta:
      return "beta";
  }
  return "linear";
}


InheritedEnergy parse_inherited_energy(const std::string &word) {
  if (word == "discount") return InheritedEnergy::discount;
  if (word == "count") return InheritedEnergy::count;
  throw std::invalid_argument("tavares: inherited = '" + word +
                              "' is not allowed; inherited must be discount or count");
}

}  // namespace crush::tavares
