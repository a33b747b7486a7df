#include "model/deck_variables.h"

#include <algorithm>
#include <cctype>
#include <cstring>

namespace crush {

std::vector<std::string> command_line_variables(int argc, char **argv) {
  std::vector<std::string> names;
  for (int i = 1; i + 1 < argc; ++i)
    if (!std::strcmp(argv[i], "-var") || !std::strcmp(argv[i], "-v")) names.emplace_back(argv[i + 1]);
  return names;
}

namespace {
std::size_t edit_distance(const std::string &a, const std::string &b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}
}  // namespace

std::string near_miss(const std::string &name, const std::vector<std::string> &candidates) {
  std::string best;
  std::size_t best_distance = 3;
  for (const std::string &c : candidates) {
    const std::size_t d = edit_distance(name, c);
    if (d < best_distance && 2 * d < name.size()) best = c, best_distance = d;
  }
  return best;
}

bool names_variable(const std::string &text, const std::string &name) {
  if (text.find("${" + name + "}") != std::string::npos) return true;
  if (name.size() == 1 && text.find("$" + name) != std::string::npos) return true;
  for (std::size_t at = text.find("v_" + name); at != std::string::npos; at = text.find("v_" + name, at + 1)) {
    const std::size_t end = at + 2 + name.size();
    const bool starts = at == 0 || !(std::isalnum(static_cast<unsigned char>(text[at - 1])) || text[at - 1] == '_');
    const bool ends = end >= text.size() || !(std::isalnum(static_cast<unsigned char>(text[end])) || text[end] == '_');
    if (starts && ends) return true;
  }
  return false;
}

std::vector<std::string> unused_variables(const std::vector<std::string> &given, const std::set<std::string> &read) {
  std::vector<std::string> unused;
  for (const std::string &name : given)
    if (!read.count(name) && std::find(unused.begin(), unused.end(), name) == unused.end()) unused.push_back(name);
  return unused;
}

std::string unused_variables_message(const std::vector<std::string> &unused, const std::vector<std::string> &declared) {
  if (unused.empty()) return "";
  std::vector<std::string> own;
  for (const std::string &name : declared)
    if (std::find(unused.begin(), unused.end(), name) == unused.end() &&
        std::find(own.begin(), own.end(), name) == own.end())
      own.push_back(name);
  std::sort(own.begin(), own.end());
  std::string message = "variable '" + unused.front() + "' is not used by this deck; its variables are ";
  for (std::size_t i = 0; i < own.size(); ++i) message += (i ? ", " : "") + own[i];
  if (own.empty()) message += "none";
  if (const std::string near = near_miss(unused.front(), own); !near.empty()) message += "; the nearest is '" + near + "'";
  if (unused.size() > 1) {
    message += "; not used either:";
    for (std::size_t i = 1; i < unused.size(); ++i) message += " '" + unused[i] + "'";
  }
  return message;
}

}  // namespace crush
