// The mesh walls' force pass without the meshes that no atom is listed near.
//
// FixWallGran::post_force_mesh visits every triangle of every mesh of the wall each step, listed
// atoms or not (the rotary tester: about 3000 triangles, most steps near none of the chamber's or
// the feed tube's). A mesh whose neighbour list on this rank is empty has no contact there either
// (its contact history holds contacts only with listed atoms): for it the pass only marks and
// clears nothing. WallMeshTrim takes such meshes out of the wall's list just before the pass and
// puts them back right after it, keeping the others in their order, so the forces are summed in
// the same order and come out the same to the bit. Walls that store per-contact forces on the
// mesh (collective per mesh) or feed compute wall/gran/local (which names meshes by index) are
// left whole.
#ifndef CRUSH_LIGGGHTS_WALL_MESH_TRIM_H
#define CRUSH_LIGGGHTS_WALL_MESH_TRIM_H

#include <vector>

#include "pointers.h"

namespace LAMMPS_NS {
class FixMeshSurface;
class FixWallGran;
}  // namespace LAMMPS_NS

namespace crush::glue {

class WallMeshTrim {
 public:
  explicit WallMeshTrim(LAMMPS_NS::LAMMPS *lmp) : lmp_(lmp) {}

  // The mesh walls and their meshes as defined; call from init() (restores a trimmed list first).
  void init();
  // Before the walls' force pass (post_force of a fix defined before them).
  void trim();
  // After it (final_integrate): every wall's list as defined.
  void restore();

 private:
  struct Wall {
    LAMMPS_NS::FixWallGran *fix = nullptr;
    std::vector<LAMMPS_NS::FixMeshSurface *> meshes;  // as defined
  };
  bool may_trim(const Wall &wall) const;

  LAMMPS_NS::LAMMPS *lmp_;
  std::vector<Wall> walls_;
  bool trimmed_ = false;
};

}  // namespace crush::glue

#endif
