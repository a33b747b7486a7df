#include "model/breakage_file.h"

#include "model/arguments.h"

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace crush {
namespace {

std::string joined(const std::vector<std::string> &words) {
  std::string s;
  for (const std::string &w : words) s += (s.empty() ? "" : ", ") + w;
  return s;
}

// The words each index variable allows (as input/common/feed.in checks them).
const std::map<std::string, std::vector<std::string>> &index_words() {
  static const std::map<std::string, std::vector<std::string>> words = {
      {"t10_norm", {"e50b", "fracture", "dimensional"}},
      {"progeny", {"linear", "gaudin-schumann", "beta"}},
      {"inherited", {"discount", "count"}},
  };
  return words;
}

bool contains(const std::vector<std::string> &names, const std::string &name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

}  // namespace

const std::vector<std::string> &breakage_file_equal_names() {
  static const std::vector<std::string> names = {"tav_sigma2", "tav_Emax_ratio", "tav_E_inf", "tav_d0",
                                                 "tav_phi",    "tav_gamma",      "tav_A",     "tav_b_prime"};
  return names;
}

const std::vector<std::string> &breakage_file_index_names() {
  static const std::vector<std::string> names = {"t10_norm", "progeny", "inherited", "beta_table"};
  return names;
}

void check_breakage_file(const std::string &path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("cannot read '" + path + "'; allowed is none or a file of breakage variables");
  const std::string allowed = "allowed are '#' comments, 'variable NAME equal NUMBER' with NAME one of " +
                              joined(breakage_file_equal_names()) + ", and 'variable NAME index WORD' with NAME one of " +
                              joined(breakage_file_index_names());
  std::string line;
  int number = 0, variables = 0;
  while (std::getline(in, line)) {
    ++number;
    const std::string where = path + ":" + std::to_string(number) + ": ";
    const std::string text = line.substr(0, line.find('#'));
    std::istringstream words(text);
    std::vector<std::string> w;
    for (std::string word; words >> word;) w.push_back(word);
    if (w.empty()) continue;
    if (w.size() != 4 || w[0] != "variable")
      throw std::invalid_argument(where + "'" + line + "' is not allowed; " + allowed);
    const std::string &name = w[1], &style = w[2], &value = w[3];
    if (contains(breakage_file_equal_names(), name)) {
      if (style != "equal")
        throw std::invalid_argument(where + "variable " + name + " is style '" + style + "'; allowed is equal (as input/common/breakage.in defines it)");
      if (!args::parse_real(value))
        throw std::invalid_argument(where + "variable " + name + ": '" + value + "' is not a number; allowed is a number");
    } else if (contains(breakage_file_index_names(), name)) {
      if (style != "index")
        throw std::invalid_argument(where + "variable " + name + " is style '" + style + "'; allowed is index (as input/common/feed.in defines it)");
      if (name == "beta_table") {
        if (!std::ifstream(value))
          throw std::invalid_argument(where + "variable beta_table: cannot read '" + value +
                                      "'; allowed is a file of rows 'n alpha beta' (docs/model.md §3.5)");
        ++variables;
        continue;
      }
      const std::vector<std::string> &choices = index_words().at(name);
      if (!contains(choices, value))
        throw std::invalid_argument(where + "variable " + name + ": '" + value + "' is not allowed; allowed are " + joined(choices));
    } else {
      throw std::invalid_argument(where + "variable '" + name + "' is not a breakage variable; " + allowed);
    }
    ++variables;
  }
  if (variables == 0) throw std::invalid_argument("'" + path + "' sets no breakage variable; " + allowed);
}

}  // namespace crush
