#include "liggghts/wall_mesh_trim.h"

#include <cstring>

#include "fix_mesh_surface.h"
#include "fix_neighlist_mesh.h"
#include "fix_wall_gran.h"
#include "modify.h"

#include "liggghts/private_access.h"

namespace crush::glue {

void WallMeshTrim::init() {
  restore();
  walls_.clear();
  LAMMPS_NS::Modify *modify = lmp_->modify;
  for (int f = 0; f < modify->nfix; ++f) {
    if (std::strncmp(modify->fix[f]->style, "wall/gran", 9) != 0) continue;
    auto *fix = static_cast<LAMMPS_NS::FixWallGran *>(modify->fix[f]);
    if (!fix->is_mesh_wall()) continue;
    Wall wall;
    wall.fix = fix;
    wall.meshes.assign(fix->mesh_list(), fix->mesh_list() + fix->n_meshes());
    walls_.push_back(wall);
  }
}

bool WallMeshTrim::may_trim(const Wall &wall) const {
  if (wall.fix->compute_wall_gran_local()) return false;
  for (LAMMPS_NS::FixMeshSurface *mesh : wall.meshes)
    if (mesh->meshforceContact() || mesh->meshforceContactStress() || !mesh->meshNeighlist()) return false;
  return true;
}

void WallMeshTrim::trim() {
  restore();
  for (Wall &wall : walls_) {
    if (!may_trim(wall)) continue;
    LAMMPS_NS::FixMeshSurface **list = wall.fix->mesh_list();
    int kept = 0;
    for (LAMMPS_NS::FixMeshSurface *mesh : wall.meshes)
      if (mesh->meshNeighlist()->getTotalNumContacts() > 0) list[kept++] = mesh;
    wall_mesh_count(wall.fix) = kept;
    trimmed_ = true;
  }
}

void WallMeshTrim::restore() {
  if (!trimmed_) return;
  for (Wall &wall : walls_) {
    LAMMPS_NS::FixMeshSurface **list = wall.fix->mesh_list();
    for (size_t m = 0; m < wall.meshes.size(); ++m) list[m] = wall.meshes[m];
    wall_mesh_count(wall.fix) = static_cast<int>(wall.meshes.size());
  }
  trimmed_ = false;
}

}  // namespace crush::glue
