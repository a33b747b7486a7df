// Commands crush/check and crush/error (see command_crush_check.cpp).
#ifndef CRUSH_LIGGGHTS_COMMAND_CRUSH_CHECK_H
#define CRUSH_LIGGGHTS_COMMAND_CRUSH_CHECK_H

namespace LAMMPS_NS {
class LAMMPS;
}

namespace crush::glue {

void crush_check_command(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg);
void crush_error_command(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg);

}  // namespace crush::glue

#endif
