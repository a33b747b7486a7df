// Validation of a DEM fit (docs/calibration.md, "Validation"): the fitted parameters predict
// experiments, with seeds the fit did not use, and each measured point is compared with the runs.
//  - per point (a sieve's % passing, the mass % above a size, η, the fraction broken, the largest
//    fragment): the mean prediction error over the runs with its 95 % interval (Student's t), and
//    the measured value's percentile in the runs' spread;
//  - within tolerance: |mean error| <= max(tolerance x |measured|, tolerance_abs) (tolerance_abs
//    in the point's unit, percentage points for every measure but the largest fragment, which has
//    the relative tolerance alone).
// The fitted parameters come back from the breakage.in a fit wrote (read_breakage_include).
#ifndef CRUSH_CALIBRATION_VALIDATION_H
#define CRUSH_CALIBRATION_VALIDATION_H

#include "calibration/calibration_dem.h"

#include <string>
#include <utility>
#include <vector>

namespace crush::calibration::dem {

// The parameters and the variant of a breakage.in written by breakage_include (or any file of
// breakage variables, src/model/breakage_file.h; what it does not set keeps the limestone
// values). Throws std::invalid_argument naming the file and the line.
std::pair<tavares::Parameters, Variant> read_breakage_include(const std::string &path);

struct PointCheck {
  std::string experiment;
  std::string measure;  // passing, above, eta, fraction_broken, largest
  double size_mm = 0.0; // the sieve (passing), the size (above); 0 otherwise
  std::string unit;     // % or mm
  double measured = 0.0;
  double predicted = 0.0;        // mean over the runs
  double sd = 0.0;               // of the runs
  int runs = 0;
  double error = 0.0;            // predicted − measured
  double half_width = 0.0;       // of the 95 % interval of the mean error
  double percentile = 0.0;       // of the measured value among the runs, 0..100
  double allowed = 0.0;          // the tolerance at this point
  bool within = false;
};

// The points of every experiment from its runs (runs[e]: the runs of experiment e).
std::vector<PointCheck> check_points(const std::vector<Experiment> &experiments, const std::vector<std::vector<RunResult>> &runs,
                                     double tolerance, double tolerance_abs);

}  // namespace crush::calibration::dem

#endif
