// The one CSV reader of the project: splitting a line into trimmed fields, the records of a
// commented table file, its header checked against the known columns, and number fields checked
// by the strict parser of src/model/arguments.h. The ledger and stream series (fixed column
// rows), the laboratory tables and the experiments files of the calibration, and crush-post use
// it; every message names the file, the line, the field and the value.
#ifndef CRUSH_MODEL_CSV_H
#define CRUSH_MODEL_CSV_H

#include <functional>
#include <istream>
#include <string>
#include <vector>

namespace crush::csv {

// The text without leading and trailing spaces, tabs and carriage returns.
std::string trim(const std::string &text);

// The comma-separated fields of a line, each trimmed; "" gives one empty field, a trailing comma
// an empty last field.
std::vector<std::string> split(const std::string &line);

// "PATH:LINE: " (the prefix of every message about a line of a file).
std::string where(const std::string &path, int line);

// A line of a table file that holds fields (line numbers from 1).
struct Record {
  int line = 0;
  std::vector<std::string> fields;
};

// The records of a commented table file: blank lines and lines whose first non-blank character is
// '#' are skipped.
std::vector<Record> read_records(std::istream &in);

// The columns a kind of table file knows, for checking its header.
struct Columns {
  std::string kind;     // "strength", "experiments": "<kind> files have the columns ..."
  std::string listing;  // the known columns in words
  // Per known column its names (the first is the canonical one; the others are accepted aliases)
  // and whether the header must have it.
  std::vector<std::vector<std::string>> names;
  std::vector<bool> required;
};

// Per field of the header record the index of its known column. Throws std::invalid_argument
//   "PATH:LINE: unknown column 'F' in the header; KIND files have the columns LISTING<hint>",
//   "PATH:LINE: column 'F' is given twice",
//   "PATH:LINE: the header lacks the column C; KIND files have the columns LISTING".
std::vector<int> header_index(const Columns &columns, const Record &header, const std::string &path,
                              const std::string &unknown_hint = "");

// The number a field holds: finite and accepted, or std::invalid_argument
//   "PATH:LINE: field NAME: 'TEXT' is not a number; allowed is ALLOWED" or
//   "PATH:LINE: field NAME: TEXT is not allowed; allowed is ALLOWED".
// `at` is where(path, line).
double number_field(const std::string &at, const std::string &name, const std::string &text,
                    const std::string &allowed, const std::function<bool(double)> &accepts);

}  // namespace crush::csv

#endif
