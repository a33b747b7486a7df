// Where a rigid body is and how it moves.
#ifndef CRUSH_MODEL_POSE_H
#define CRUSH_MODEL_POSE_H

#include <Eigen/Core>

namespace crush {

// Centre of mass, rotation body frame -> space (columns: the body's principal axes in space),
// velocity and angular velocity in space.
struct Pose {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d omega = Eigen::Vector3d::Zero();

  // The pose of a body placed at `relative` in this body's frame, moving rigidly with it
  // (velocity v + ω×r at its centre, same ω).
  Pose compose(const Pose &relative) const {
    const Eigen::Vector3d r = rotation * relative.centre;
    return {centre + r, rotation * relative.rotation, velocity + omega.cross(r), omega};
  }
};

}  // namespace crush

#endif
