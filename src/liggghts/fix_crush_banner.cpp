#include "liggghts/fix_crush_banner.h"

#include "comm.h"
#include "error.h"
#include "update.h"

namespace LAMMPS_NS {

FixCrushBanner::FixCrushBanner(LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg) {
  if (narg != 3) error->all(FLERR, "Illegal fix crush/banner command: it takes no arguments");
}

int FixCrushBanner::setmask() { return 0; }

void FixCrushBanner::init() {
  if (comm->me != 0) return;
  const char *line = "liggghts-crush: fix crush/banner active\n";
  if (screen) fputs(line, screen);
  if (logfile) fputs(line, logfile);
}

}  // namespace LAMMPS_NS
