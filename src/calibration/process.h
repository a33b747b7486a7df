// Running another program (gnuplot, xvfb-run) from our tools.
#ifndef CRUSH_CALIBRATION_PROCESS_H
#define CRUSH_CALIBRATION_PROCESS_H

#include <string>
#include <vector>

namespace crush {

// Runs a program (searched in PATH) with arguments, in folder cwd when not empty; returns its exit
// status (128 + the signal when a signal ended it), or throws std::runtime_error naming the
// program when it cannot be started.
int run_program(const std::vector<std::string> &argv, const std::string &cwd = "");

}  // namespace crush

#endif
