#include "model/csv.h"

#include "model/arguments.h"

#include <algorithm>
#include <optional>
#include <set>
#include <stdexcept>

namespace crush::csv {

std::string trim(const std::string &text) {
  const auto first = text.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of(" \t\r") - first + 1);
}

std::vector<std::string> split(const std::string &line) {
  std::vector<std::string> fields;
  std::string::size_type start = 0;
  while (true) {
    const auto comma = line.find(',', start);
    fields.push_back(trim(line.substr(start, comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return fields;
}

std::string where(const std::string &path, int line) {
  return path + ":" + std::to_string(line) + ": ";
}

std::vector<Record> read_records(std::istream &in) {
  std::vector<Record> records;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    const std::string text = trim(line);
    if (text.empty() || text[0] == '#') continue;
    records.push_back({number, split(text)});
  }
  return records;
}

std::vector<int> header_index(const Columns &columns, const Record &header, const std::string &path,
                              const std::string &unknown_hint) {
  const std::string at = where(path, header.line);
  const std::string files_have = "; " + columns.kind + " files have the columns " + columns.listing;
  std::vector<int> index;
  std::set<int> seen;
  for (const std::string &field : header.fields) {
    int found = -1;
    for (std::size_t c = 0; c < columns.names.size(); ++c)
      if (std::find(columns.names[c].begin(), columns.names[c].end(), field) !=
          columns.names[c].end())
        found = static_cast<int>(c);
    if (found < 0)
      throw std::invalid_argument(at + "unknown column '" + field + "' in the header" + files_have +
                                  unknown_hint);
    if (!seen.insert(found).second)
      throw std::invalid_argument(at + "column '" + field + "' is given twice");
    index.push_back(found);
  }
  for (std::size_t c = 0; c < columns.names.size(); ++c)
    if (columns.required[c] && !seen.count(static_cast<int>(c)))
      throw std::invalid_argument(at + "the header lacks the column " + columns.names[c][0] +
                                  files_have);
  return index;
}

double number_field(const std::string &at, const std::string &name, const std::string &text,
                    const std::string &allowed, const std::function<bool(double)> &accepts) {
  const std::optional<double> value = args::parse_real(text);
  if (!value)
    throw std::invalid_argument(at + "field " + name + ": '" + text +
                                "' is not a number; allowed is " + allowed);
  if (!accepts(*value))
    throw std::invalid_argument(at + "field " + name + ": " + text +
                                " is not allowed; allowed is " + allowed);
  return *value;
}

}  // namespace crush::csv
