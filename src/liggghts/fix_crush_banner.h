// fix crush/banner: example style of the build foundation; prints one line at every init.
#ifndef CRUSH_LIGGGHTS_FIX_CRUSH_BANNER_H
#define CRUSH_LIGGGHTS_FIX_CRUSH_BANNER_H

#include "fix.h"

namespace LAMMPS_NS {

class FixCrushBanner : public Fix {
 public:
  FixCrushBanner(LAMMPS *lmp, int narg, char **arg);
  int setmask() override;
  void init() override;
};

}  // namespace LAMMPS_NS

#endif
