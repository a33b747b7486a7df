// Creation and inspection of multisphere rigid bodies at run time (fragments, fed particles),
// through LIGGGHTS's own insertion path: ParticleToInsertMultisphere::insert creates the atoms
// and the body, FixMultisphere::add_body_finalize gives the new bodies their ids.
#ifndef CRUSH_LIGGGHTS_BODY_BUILDER_H
#define CRUSH_LIGGGHTS_BODY_BUILDER_H

#include <Eigen/Core>
#include <vector>

#include "model/clump.h"

namespace LAMMPS_NS {
class LAMMPS;
class FixMultisphere;
}  // namespace LAMMPS_NS

namespace crush::glue {

// Where a rigid body is and how it moves: centre of mass, rotation body frame -> space (columns:
// the body's principal axes in space), velocity and angular velocity in space.
struct BodyPose {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d omega = Eigen::Vector3d::Zero();
};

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

// Collective: atom tags, atom map and body ids of the bodies created since the last call.
void finalize_new_bodies(LAMMPS_NS::LAMMPS *lmp, LAMMPS_NS::FixMultisphere *ms, int created_atoms);

// Pose of the local body with multisphere index ibody.
BodyPose body_pose(LAMMPS_NS::FixMultisphere *ms, int ibody);

}  // namespace crush::glue

#endif
