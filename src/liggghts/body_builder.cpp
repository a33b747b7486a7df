#include "liggghts/body_builder.h"

#include <mpi.h>

#include <algorithm>
#include <stdexcept>

#include "atom.h"
#include "fix_multisphere.h"
#include "lammps.h"
#include "math_extra.h"
#include "multisphere.h"
#include "particleToInsert_multisphere.h"

namespace crush::glue {

int create_body(LAMMPS_NS::LAMMPS *lmp, const BodySpec &spec) {
  const int n = static_cast<int>(spec.spheres.size());
  if (n < 1) throw std::invalid_argument("create_body: a body needs at least one sphere");
  LAMMPS_NS::ParticleToInsertMultisphere pti(lmp, n);
  pti.groupbit = spec.groupbit;
  pti.atom_type = spec.atom_type;
  pti.density_ins = spec.density;
  pti.mass_ins = spec.mass;
  pti.type_ms = 1;

  const BodyPose &pose = spec.pose;
  double total_volume = 0.0, bound = 0.0;
  for (const Sphere &s : spec.spheres) {
    total_volume += s.radius * s.radius * s.radius;
    bound = std::max(bound, s.centre.norm() + s.radius);
  }
  for (int i = 0; i < n; ++i) {
    const Sphere &s = spec.spheres[i];
    const Eigen::Vector3d x = pose.centre + pose.rotation * s.centre;
    for (int k = 0; k < 3; ++k) {
      pti.x_ins[i][k] = x[k];
      pti.displace[i][k] = s.centre[k];
    }
    pti.radius_ins[i] = s.radius;
    pti.volumeweight[i] = s.radius * s.radius * s.radius / total_volume;
  }
  pti.volume_ins = spec.mass / spec.density;
  pti.r_bound_ins = bound;
  for (int k = 0; k < 3; ++k) {
    pti.xcm_ins[k] = pose.centre[k];
    pti.x_bound_ins[k] = pose.centre[k];
    pti.xcm_to_xbound[k] = 0.0;
    pti.v_ins[k] = pose.velocity[k];
    pti.omega_ins[k] = pose.omega[k];
    pti.inertia[k] = spec.moments[k];
    pti.ex_space[k] = pose.rotation(k, 0);
    pti.ey_space[k] = pose.rotation(k, 1);
    pti.ez_space[k] = pose.rotation(k, 2);
  }
  const int first = lmp->atom->nlocal;
  pti.insert();
  return first;
}

void finalize_new_bodies(LAMMPS_NS::LAMMPS *lmp, LAMMPS_NS::FixMultisphere *ms) {
  LAMMPS_NS::Atom *atom = lmp->atom;
  // Atoms were removed and created since natoms was last right: count them again.
  const LAMMPS_NS::bigint nlocal = atom->nlocal;
  MPI_Allreduce(&nlocal, &atom->natoms, 1, MPI_LMP_BIGINT, MPI_SUM, lmp->world);
  if (atom->tag_enable) {
    atom->tag_extend();
    if (atom->map_style) {
      atom->nghost = 0;
      atom->map_init();
      atom->map_set();
    }
  }
  ms->add_body_finalize();
}

BodyPose body_pose(LAMMPS_NS::FixMultisphere *ms, int ibody) {
  LAMMPS_NS::Multisphere &data = ms->data();
  BodyPose pose;
  double x[3], v[3], w[3], q[4], m[3][3];
  data.xcm(x, ibody);
  data.vcm(v, ibody);
  data.omega(w, ibody);
  data.quat(q, ibody);
  MathExtra::quat_to_mat(q, m);
  for (int k = 0; k < 3; ++k) {
    pose.centre[k] = x[k];
    pose.velocity[k] = v[k];
    pose.omega[k] = w[k];
    for (int l = 0; l < 3; ++l) pose.rotation(k, l) = m[k][l];
  }
  return pose;
}

}  // namespace crush::glue
