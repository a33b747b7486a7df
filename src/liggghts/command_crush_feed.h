// Command crush/feed (see command_crush_feed.cpp).
#ifndef CRUSH_LIGGGHTS_COMMAND_CRUSH_FEED_H
#define CRUSH_LIGGGHTS_COMMAND_CRUSH_FEED_H

#include <string>

namespace LAMMPS_NS {
class LAMMPS;
}

namespace crush {
class ConvexPolyhedron;
}

namespace crush::glue {

void crush_feed_command(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg);

// Forgets the feeds of this instance (their fixes are gone after `clear`; style_registry.cpp).
void forget_feeds(LAMMPS_NS::LAMMPS *lmp);

// What a particle placed in space overlaps first, on any rank (call on every rank), in words, or
// "": the box (non-periodic sides), a mesh wall, a primitive plane wall, an atom.
std::string first_overlap(LAMMPS_NS::LAMMPS *lmp, const ConvexPolyhedron &placed);

}  // namespace crush::glue

#endif
