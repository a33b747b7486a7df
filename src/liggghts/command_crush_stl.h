// Command crush/stl: the size and mass of a particle STL file (ASCII or binary), as deck variables.
//
//   crush/stl FILE density RHO prefix NAME [instead OWN|none] [hull yes|no]
//
// With `instead OWN` (not none) the file OWN is used instead of FILE (a user's own particle: the
// decks' -var particle_stl). The particle is the convex hull of the file's vertices (what crush/feed
// simulates): a file that is not a closed, consistently oriented surface is refused, and so is a
// non-convex one (its mesh and hull volumes named) unless `hull yes` (then a warning). Defines NAME_file (string: the file used), NAME_own (1 when OWN was used, else 0) and,
// as numbers in SI units, NAME_volume (m³), NAME_mass (kg, volume × RHO), NAME_size (volume-
// equivalent diameter, m), NAME_bound (distance of the farthest vertex from the file's origin, which
// crush/feed places at the feed position, m) and NAME_faces (the faces of the shape: coplanar triangles count once, so the binary and ASCII forms of
// a shape give the same count). Prints one line.
#ifndef CRUSH_LIGGGHTS_COMMAND_CRUSH_STL_H
#define CRUSH_LIGGGHTS_COMMAND_CRUSH_STL_H

namespace LAMMPS_NS {
class LAMMPS;
}

namespace crush::glue {

void crush_stl_command(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg);

}  // namespace crush::glue

#endif
