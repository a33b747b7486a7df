// crush-calibrate: shared pieces of the sub-commands (lab, dem, synth): input errors, the
// laboratory tables, number formats, estimates in the report and in fit.json, and figures drawn
// by gnuplot.
#ifndef CRUSH_TOOLS_CALIBRATE_CALIBRATE_H
#define CRUSH_TOOLS_CALIBRATE_CALIBRATE_H

#include "calibration/calibration.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <stdexcept>
#include <string>
#include <vector>

namespace crush::calibrate {

// An input error: "FILE:LINE: message", exit status 1.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A prediction outside the tolerance the user gave (validate): exit status 3.
struct OutsideTolerance : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The sub-commands, each adding itself to the program's command line.
void setup_lab(CLI::App &app);
void setup_dem(CLI::App &app);
void setup_validate(CLI::App &app);
void setup_synth(CLI::App &app);

// ---- laboratory tables (tables.cpp)
// -------------------------------------------------------------- CSV files with a header row
// (docs/calibration.md); every refusal names the file, the line, the field and the value.
std::vector<calibration::StrengthRecord> read_strength(const std::string &path);
// Rows without size_m get default_size (0: none).
std::vector<calibration::T10Record> read_t10(const std::string &path, double default_size);
std::vector<calibration::RepeatedRecord> read_repeated(const std::string &path);

// ---- numbers and report pieces (report.cpp)
// ------------------------------------------------------
std::string format(const char *fmt, double value);  // one printf conversion of value
std::string g(double value);                        // %.6g
std::string g4(double value);                       // %.4g
std::string mm(double size);                        // "4 mm" from metres
std::string seconds_text(double seconds);           // "42 s", "3.5 min"

// A fitted value in fit.json: value, ci95 (null when not computed), fixed, at_bound.
nlohmann::json estimate_json(const calibration::Estimate &e);
// A fitted value in the report: "value unit  95 % CI [low, high]", "(fixed)", "(no CI)".
std::string estimate_text(const calibration::Estimate &e, const std::string &unit = "");

// A figure: its name, the data file '<name>.dat' and the gnuplot commands that read it.
struct Figure {
  std::string name, data, commands;
};
// Writes data and script into dir; gnuplot draws one file per format (png, svg), as crush-post
// plot does.
void draw(const std::string &dir, const Figure &figure, const std::vector<std::string> &formats);

}  // namespace crush::calibrate

#endif
