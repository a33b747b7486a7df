// Commands crush/check and crush/error (see command_crush_check.cpp).
#ifndef CRUSH_LIGGGHTS_COMMAND_CRUSH_CHECK_H
#define CRUSH_LIGGGHTS_COMMAND_CRUSH_CHECK_H

#include <string>

namespace LAMMPS_NS {
class LAMMPS;
}

namespace crush::glue {

void crush_check_command(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg);
void crush_error_command(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg);

// The deck that restart files written from now on name in their seal (fix crush/checkpoint's deck);
// the restart rule of crush/check refuses a file that names another deck than its WHO.
void set_restart_deck(const std::string &deck);

}  // namespace crush::glue

#endif
