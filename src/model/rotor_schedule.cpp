#include "model/rotor_schedule.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace crush {

RotorSchedule::RotorSchedule(double reach) : reach_(reach) {
  if (!(reach > 0.0) || !std::isfinite(reach))
    throw std::runtime_error("rotor schedule: reach " + std::to_string(reach) +
                             " m is not allowed; the mesh needs a node off the axis (reach > 0)");
}

void RotorSchedule::jump_every(int steps) {
  if (steps < 1)
    throw std::runtime_error("rotor schedule: every " + std::to_string(steps) +
                             " is not allowed; use a whole number of steps >= 1");
  every_ = steps;
}

void RotorSchedule::allowed_lag(double lag) {
  if (!(lag >= 0.0) || !std::isfinite(lag))
    throw std::runtime_error("rotor schedule: lag " + std::to_string(lag) +
                             " m is not allowed; use a distance >= 0");
  every_ = 0;
  allowed_lag_ = lag;
}

double RotorSchedule::lag() const { return reach_ * std::abs(mesh_angle_ - true_angle_); }

double RotorSchedule::advance(double omega, double dt, bool held) {
  const double step_angle = omega * dt;
  const bool in_step = mesh_angle_ == true_angle_;  // the mesh was where the rotor is
  true_angle_ += step_angle;
  ++steps_;
  if (held) {
    caught_up_ = false;
    return 0.0;
  }
  double target = mesh_angle_;
  if (every_ > 0) {
    // Counted from the first step, a jump at steps 1, 1 + K, 1 + 2K, ... or at once after a hold.
    if (!caught_up_ || (steps_ - 1) % every_ == 0)
      target = true_angle_ + 0.5 * (every_ - 1) * step_angle;
  } else {
    const double allowed = allowed_lag_ / reach_;
    if (std::abs(true_angle_ - mesh_angle_) > allowed || !caught_up_) {
      const double lead = (step_angle != 0.0 && std::abs(step_angle) < allowed) ? allowed : 0.0;
      target = true_angle_ + std::copysign(lead, step_angle);
    }
  }
  caught_up_ = true;
  if (in_step && target == true_angle_) {  // the plain every-step rotation, turned by omega*dt exactly
    mesh_angle_ = target;
    return step_angle;
  }
  const double turn = target - mesh_angle_;
  mesh_angle_ = target;
  return turn;
}

}  // namespace crush
