// Velocity Verlet's offset of the kinetic energy at a full step (docs/model.md §8.1). The integrator
// updates a body's velocity in two half kicks, v(n+½) = v(n) + ½·dt·F(n)/m, so the kinetic energy at
// the full step exceeds that of the half steps the contact work is booked at by
//     ½·m·v(n)² − [½·m·v(n+½)² − ½·dt·F(n)·v(n+½)] = dt²·|F(n)|²/(8m)
// exactly, and the same holds for the angular momentum with the torque and the inertia. The offset
// vanishes when no force acts; during a contact it is (ω·dt)²/4 of the contact's stored energy
// (ω² = K/m), which with velocity Verlet is an error of the full-step energy, not energy: a
// harmonic contact conserves ½mv² + ½Kx² − offset exactly (velocity Verlet's shadow energy).
#ifndef CRUSH_MODEL_VERLET_OFFSET_H
#define CRUSH_MODEL_VERLET_OFFSET_H

namespace crush::contact {

// dt²/8·|F|²/m for a body of mass m under the total force F (J); 0 for a body without mass.
inline double verlet_offset_translation(double dt, const double force[3], double mass) {
  if (!(mass > 0.0)) return 0.0;
  const double f2 = force[0] * force[0] + force[1] * force[1] + force[2] * force[2];
  return 0.125 * dt * dt * f2 / mass;
}

// dt²/8·Σ_k t_k²/I_k for a torque t given in the body's principal axes (t_k = T·e_k) with principal
// moments I_k (J); an axis without inertia (a point or a line) takes no rotation about it.
inline double verlet_offset_rotation(double dt, const double principal_torque[3], const double inertia[3]) {
  double sum = 0.0;
  for (int k = 0; k < 3; ++k)
    if (inertia[k] > 0.0) sum += principal_torque[k] * principal_torque[k] / inertia[k];
  return 0.125 * dt * dt * sum;
}

}  // namespace crush::contact

#endif
