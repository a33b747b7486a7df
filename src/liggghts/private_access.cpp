// The only file that reaches into LIGGGHTS's private members.
//
// Modify::fix_map is private and Input::command_map is protected; so are the variable names and
// the random generators of Variable (crush/run_scope), TriMesh::precision_trimesh and
// FixWallGran::n_FixMesh_. The explicit-instantiation access idiom
// below is the one legal way to name them from outside: access checks do not apply to the
// template arguments of an explicit instantiation.
#include "liggghts/private_access.h"

#include <map>

#include "fix.h"
#include "fix_wall_gran.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"

#include "random_mars.h"
#include "tri_mesh.h"
#include "variable.h"

namespace crush::glue {
namespace {

template <typename Tag, typename Tag::type Member>
struct MemberThief {
  friend typename Tag::type stolen(Tag) { return Member; }
};

struct FixMapTag {
  using type = std::map<std::string, FixCreator> *LAMMPS_NS::Modify::*;
  friend type stolen(FixMapTag);
};
struct CommandMapTag {
  using type = std::map<std::string, CommandCreator> *LAMMPS_NS::Input::*;
  friend type stolen(CommandMapTag);
};

struct VariableCountTag {
  using type = int LAMMPS_NS::Variable::*;
  friend type stolen(VariableCountTag);
};
struct VariableNamesTag {
  using type = char **LAMMPS_NS::Variable::*;
  friend type stolen(VariableNamesTag);
};
struct RandomEqualTag {
  using type = LAMMPS_NS::RanMars *LAMMPS_NS::Variable::*;
  friend type stolen(RandomEqualTag);
};
struct RandomAtomTag {
  using type = LAMMPS_NS::RanMars *LAMMPS_NS::Variable::*;
  friend type stolen(RandomAtomTag);
};

struct MeshPrecisionTag {
  using type = double (LAMMPS_NS::TriMesh::*)();
  friend type stolen(MeshPrecisionTag);
};
struct WallMeshCountTag {
  using type = int LAMMPS_NS::FixWallGran::*;
  friend type stolen(WallMeshCountTag);
};

template struct MemberThief<FixMapTag, &LAMMPS_NS::Modify::fix_map>;
template struct MemberThief<CommandMapTag, &LAMMPS_NS::Input::command_map>;
template struct MemberThief<VariableCountTag, &LAMMPS_NS::Variable::nvar>;
template struct MemberThief<VariableNamesTag, &LAMMPS_NS::Variable::names>;
template struct MemberThief<RandomEqualTag, &LAMMPS_NS::Variable::randomequal>;
template struct MemberThief<RandomAtomTag, &LAMMPS_NS::Variable::randomatom>;
template struct MemberThief<MeshPrecisionTag, &LAMMPS_NS::TriMesh::precision_trimesh>;
template struct MemberThief<WallMeshCountTag, &LAMMPS_NS::FixWallGran::n_FixMesh_>;

}  // namespace

void add_fix_style(LAMMPS_NS::LAMMPS *lmp, const std::string &name, FixCreator create) {
  (*(lmp->modify->*stolen(FixMapTag{})))[name] = create;
}

void add_command_style(LAMMPS_NS::LAMMPS *lmp, const std::string &name, CommandCreator run) {
  (*(lmp->input->*stolen(CommandMapTag{})))[name] = run;
}

std::vector<std::string> variable_names(LAMMPS_NS::LAMMPS *lmp) {
  std::vector<std::string> out;
  if (!lmp || !lmp->input || !lmp->input->variable) return out;
  LAMMPS_NS::Variable *v = lmp->input->variable;
  const int n = v->*stolen(VariableCountTag{});
  char **names = v->*stolen(VariableNamesTag{});
  for (int i = 0; i < n; ++i) out.emplace_back(names[i]);
  return out;
}

void reset_variable_random(LAMMPS_NS::LAMMPS *lmp) {
  if (!lmp || !lmp->input || !lmp->input->variable) return;
  LAMMPS_NS::Variable *v = lmp->input->variable;
  for (LAMMPS_NS::RanMars *LAMMPS_NS::Variable::*member :
       {stolen(RandomEqualTag{}), stolen(RandomAtomTag{})}) {
    delete (v->*member);
    (v->*member) = nullptr;
  }
}

double mesh_precision(LAMMPS_NS::TriMesh *mesh) { return (mesh->*stolen(MeshPrecisionTag{}))(); }

int &wall_mesh_count(LAMMPS_NS::FixWallGran *wall) { return wall->*stolen(WallMeshCountTag{}); }

}  // namespace crush::glue
