// crush-calibrate: fits the Tavares breakage model to laboratory data (docs/calibration.md).
//   lab    strength distribution (E∞, d0, φ, σ², Emax/E50) from single-particle fracture energies,
//          A and b′ of every t10 normalisation from (energy, t10) pairs, γ from impacts to
//          breakage; prints the values with 95 % intervals and the goodness of fit, and writes
//          fit.json, a breakage.in for the decks and plots of data against model (gnuplot).
//          (lab_command.cpp)
//   dem    fits breakage parameters to the user's impact tests by running the impact plate and
//          rotary tester decks, jointly when both are given (several seeds per candidate, runs in
//          parallel processes, cached), for every discrete
//          model choice given; writes the best fit, residuals per sieve, measured-vs-simulated
//          curves and breakage.in files. (dem_command.cpp)
//   validate  predicts experiments with a dem fit's parameters and seeds the fit did not use: per
//          point the mean prediction error with its 95 % interval and the measured value's
//          percentile among the runs; exit status 3 when a point lies outside --tolerance.
//          (validate_command.cpp)
//   synth  writes synthetic laboratory data drawn from given parameters (examples, tests).
//          (synth_command.cpp)
#include "tools/calibrate/calibrate.h"

#include "model/version.h"

#include <iostream>

int main(int argc, char **argv) {
  CLI::App app{"crush-calibrate " + std::string(crush::version()) +
               ": fits the Tavares breakage model to laboratory data (docs/calibration.md)"};
  app.require_subcommand(1);
  crush::calibrate::setup_lab(app);
  crush::calibrate::setup_dem(app);
  crush::calibrate::setup_validate(app);
  crush::calibrate::setup_synth(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError &e) {
    return app.exit(e);
  } catch (const crush::calibrate::OutsideTolerance &e) {
    std::cerr << "crush-calibrate: " << e.what() << "\n";
    return 3;
  } catch (const std::exception &e) {
    std::cerr << "crush-calibrate: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
