// When a rotating mesh must turn, and by how much, if it is turned in jumps.
//
// The rotor's true angle advances by omega*dt every step; the mesh follows in jumps so that no node
// is ever more than the allowed lag (a distance at the mesh's reach, its largest distance from the
// axis) away from where the true rotation would put it. The wall velocity omega x r is the fix's
// business and stays exact every step; this class only keeps the angles.
//
// Two rules:
//  - every K: jump every K steps to the angle the rotor has in the middle of the coming K steps,
//    so the error is at most (K-1)/2·|omega|·dt (K = 1 is the plain every-step rotation);
//  - lag D: jump as soon as the error would exceed D/reach, to D/reach ahead of the true angle, so
//    the error stays within ±D/reach and a jump comes every ~2D/(|omega|·reach·dt) steps (every
//    step, without lead, when one step turns the rim further than D).
// While no body can reach the rotor the mesh need not move at all (held); the first step a body
// can, the mesh catches up by the whole accumulated angle.
#ifndef CRUSH_MODEL_ROTOR_SCHEDULE_H
#define CRUSH_MODEL_ROTOR_SCHEDULE_H

namespace crush {

class RotorSchedule {
 public:
  // reach: largest distance of a mesh node from the axis (m), > 0.
  explicit RotorSchedule(double reach);

  void jump_every(int steps);      // steps >= 1
  void allowed_lag(double lag);    // lag >= 0 (m at the reach)
  void set_allowed_lag(double lag) { allowed_lag_ = lag; }  // a new value under the lag rule
  bool uses_lag_rule() const { return every_ == 0; }
  double allowed() const { return allowed_lag_; }   // m at the reach (the lag rule)

  // Advances the true angle by omega*dt. held: no body can reach the mesh this step (it stays
  // put). Returns the angle the mesh must turn by in this step (0 when it stays).
  double advance(double omega, double dt, bool held);

  double true_angle() const { return true_angle_; }
  double mesh_angle() const { return mesh_angle_; }
  double reach() const { return reach_; }
  double lag() const;               // |mesh - true| · reach now (m)

 private:
  double reach_;
  int every_ = 1;                   // 0: the lag rule
  double allowed_lag_ = 0.0;
  double true_angle_ = 0.0;
  double mesh_angle_ = 0.0;
  long steps_ = 0;
  bool caught_up_ = true;           // the mesh followed the last step it was not held
};

}  // namespace crush

#endif
