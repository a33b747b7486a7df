// Number formats, estimates in the report and in fit.json, and figures drawn by gnuplot.
#include "tools/calibrate/calibrate.h"

#include "calibration/process.h"
#include "model/ledger.h"

#include <cmath>
#include <cstdio>

namespace crush::calibrate {

std::string format(const char *fmt, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, fmt, value);
  return buffer;
}
std::string g(double value) { return format("%.6g", value); }
std::string g4(double value) { return format("%.4g", value); }
std::string mm(double size) { return g(size * 1e3) + " mm"; }
std::string seconds_text(double s) {
  return s < 120 ? format("%.0f s", s) : format("%.1f min", s / 60.0);
}

nlohmann::json estimate_json(const calibration::Estimate &e) {
  nlohmann::json j = {{"value", e.value}};
  if (std::isfinite(e.low) && std::isfinite(e.high))
    j["ci95"] = {e.low, e.high};
  else
    j["ci95"] = nullptr;
  j["fixed"] = e.fixed;
  j["at_bound"] = e.at_bound;
  return j;
}

std::string estimate_text(const calibration::Estimate &e, const std::string &unit) {
  if (e.fixed) return g(e.value) + unit + " (fixed)";
  std::string s = g(e.value) + unit;
  s += std::isfinite(e.low) ? "  95 % CI [" + g(e.low) + ", " + g(e.high) + "]" : "  (no CI)";
  if (e.at_bound) s += "  at search bound";
  return s;
}

void draw(const std::string &dir, const Figure &f, const std::vector<std::string> &formats) {
  write_text_atomically(dir + "/" + f.name + ".dat", f.data);
  std::string script = "# gnuplot script written by crush-calibrate; run in this folder: gnuplot " +
                       f.name + ".gp\n";
  for (const std::string &fmt : formats) {
    script += fmt == "png" ? "set terminal pngcairo size 900,600 font 'sans,11'\n"
                           : "set terminal svg size 900,600 font 'sans,11'\n";
    script += "set output '" + f.name + "." + fmt + "'\n" + f.commands + "unset output\n";
  }
  write_text_atomically(dir + "/" + f.name + ".gp", script);
  if (run_program({"gnuplot", f.name + ".gp"}, dir) != 0)
    throw std::runtime_error("gnuplot failed on " + dir + "/" + f.name + ".gp");
}

}  // namespace crush::calibrate
