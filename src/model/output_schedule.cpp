#include "model/output_schedule.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <regex>
#include <sstream>
#include <stdexcept>

namespace crush {

OutputSchedule::OutputSchedule(double interval) : interval_(interval) {
  if (!(interval > 0.0) || !std::isfinite(interval))
    throw std::invalid_argument("interval " + std::to_string(interval) + " is not allowed; allowed is > 0 s");
}

double OutputSchedule::first_at_or_after(double t) const {
  const double k = std::ceil(t / interval_ - 1e-9);
  return k * interval_;
}

void OutputSchedule::written(double t) {
  const double k = std::floor(t / interval_ + 1e-9) + 1.0;
  next_ = k * interval_;
}

std::string pvd_collection(const std::vector<CollectionEntry> &entries) {
  std::string text = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n  <Collection>\n";
  char line[64];
  for (const CollectionEntry &e : entries) {
    std::snprintf(line, sizeof line, "%.17g", e.time);
    std::string file;
    for (char c : e.file) {
      if (c == '&') file += "&amp;";
      else if (c == '"') file += "&quot;";
      else if (c == '<') file += "&lt;";
      else file += c;
    }
    text += "    <DataSet timestep=\"" + std::string(line) + "\" part=\"0\" file=\"" + file + "\"/>\n";
  }
  return text + "  </Collection>\n</VTKFile>\n";
}

std::vector<CollectionEntry> read_pvd_collection(const std::string &text) {
  static const std::regex dataset("<DataSet timestep=\"([^\"]+)\"[^>]* file=\"([^\"]*)\"");
  std::vector<CollectionEntry> entries;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), dataset); it != std::sregex_iterator(); ++it) {
    std::string file = (*it)[2];
    for (const auto &[from, to] : {std::pair<std::string, std::string>{"&quot;", "\""}, {"&lt;", "<"}, {"&amp;", "&"}})
      for (std::size_t at; (at = file.find(from)) != std::string::npos;) file.replace(at, from.size(), to);
    entries.push_back({std::strtod((*it)[1].str().c_str(), nullptr), file});
  }
  return entries;
}

std::string dump_file_name(const std::string &pattern, long long step) {
  const std::size_t star = pattern.find('*');
  if (star == std::string::npos) return pattern;
  return pattern.substr(0, star) + std::to_string(step) + pattern.substr(star + 1);
}

std::string rounded_row(const std::string &row, int digits) {
  std::istringstream fields(row);
  std::string out;
  for (std::string field; fields >> field;) {
    if (!out.empty()) out += ' ';
    const bool integer = field.find_first_of(".eE") == std::string::npos;
    char *end = nullptr;
    const double value = std::strtod(field.c_str(), &end);
    if (integer || *end != '\0' || !std::isfinite(value)) {
      out += field;
      continue;
    }
    char text[40];
    std::snprintf(text, sizeof text, "%.*g", digits, value);
    out += text;
  }
  return out;
}

}  // namespace crush
