// Creation and inspection of multisphere rigid bodies at run time (fragments, fed particles),
// through LIGGGHTS's own insertion path: ParticleToInsertMultisphere::insert creates the atoms
// and the body, FixMultisphere::add_body_finalize gives the new bodies their ids.
#ifndef CRUSH_LIGGGHTS_BODY_BUILDER_H
#define CRUSH_LIGGGHTS_BODY_BUILDER_H

#include <Eigen/Core>
#include <vector>

#include "model/clump.h"
#include "model/pose.h"

namespace LAMMPS_NS {
class LAMMPS;
class FixMultisphere;
}  // namespace LAMMPS_NS

namespace crush::glue {

using BodyPose = crush::Pose;

// A body to create: its clump (sphere centres in the principal frame), mass properties and pose.
struct BodySpec {
  std::vector<Sphere> spheres;
  double mass = 0.0;
  double density = 0.0;                      // of the material: gives the contact model its size L
  Eigen::Vector3d moments = Eigen::Vector3d::Zero();  // principal moments of inertia
  BodyPose pose;
  int atom_type = 1;
  int groupbit = 0;
};

// Creates the body's atoms and rigid body on this rank (call on one rank only). Returns the local
// index of its first atom; its atoms are the next spheres.size() local atoms. Call
// finalize_new_bodies() on all ranks once every body of this step is created.
int create_body(LAMMPS_NS::LAMMPS *lmp, const BodySpec &spec);

// Collective: atom count, atom tags, atom map and body ids after bodies were removed and created.
void finalize_new_bodies(LAMMPS_NS::LAMMPS *lmp, LAMMPS_NS::FixMultisphere *ms);

// Pose of the local body with multisphere index ibody.
BodyPose body_pose(LAMMPS_NS::FixMultisphere *ms, int ibody);

}  // namespace crush::glue

#endif
