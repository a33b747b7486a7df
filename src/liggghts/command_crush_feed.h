// Command crush/feed (see command_crush_feed.cpp).
#ifndef CRUSH_LIGGGHTS_COMMAND_CRUSH_FEED_H
#define CRUSH_LIGGGHTS_COMMAND_CRUSH_FEED_H

namespace LAMMPS_NS {
class LAMMPS;
}

namespace crush::glue {

void crush_feed_command(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg);

}  // namespace crush::glue

#endif
