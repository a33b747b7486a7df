// The only way into LIGGGHTS's private members (private_access.cpp is the only file that names
// them): the fix and command style maps of an instance (style registration,
// src/liggghts/style_registry.h), the variable names and random generators of Variable
// (crush/run_scope, src/liggghts/command_crush_run_scope.h), a triangle mesh's precision
// (dt_action follow, src/liggghts/contact_following_step.h) and the number of meshes a mesh wall
// loops over (src/liggghts/wall_mesh_trim.h).
#ifndef CRUSH_LIGGGHTS_PRIVATE_ACCESS_H
#define CRUSH_LIGGGHTS_PRIVATE_ACCESS_H

#include <string>
#include <vector>

namespace LAMMPS_NS {
class LAMMPS;
class Fix;
class FixWallGran;
class TriMesh;
}  // namespace LAMMPS_NS

namespace crush::glue {

using FixCreator = LAMMPS_NS::Fix *(*)(LAMMPS_NS::LAMMPS *, int, char **);
using CommandCreator = void (*)(LAMMPS_NS::LAMMPS *, int, char **);

// Puts a fix style into Modify::fix_map (private) and a command into Input::command_map
// (protected) of this instance; lmp->modify, lmp->input must exist.
void add_fix_style(LAMMPS_NS::LAMMPS *lmp, const std::string &name, FixCreator create);
void add_command_style(LAMMPS_NS::LAMMPS *lmp, const std::string &name, CommandCreator run);

// The names of the variables defined now, in definition order (Variable keeps them private).
std::vector<std::string> variable_names(LAMMPS_NS::LAMMPS *lmp);

// Drops the generators of random()/normal() in equal- and atom-style variables: the next use seeds
// them again with its own seed, as in a fresh process (LIGGGHTS seeds them once per process).
void reset_variable_random(LAMMPS_NS::LAMMPS *lmp);

// The mesh's precision (m): LIGGGHTS resolves a sphere's distance to a triangle within it.
double mesh_precision(LAMMPS_NS::TriMesh *mesh);

// The number of meshes the wall's force pass loops over, the first entries of mesh_list().
int &wall_mesh_count(LAMMPS_NS::FixWallGran *wall);

}  // namespace crush::glue

#endif
