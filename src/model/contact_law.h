// The contact laws of docs/model.md §2: hysteretic linear spring normal force (Walton–Braun type,
// no viscous term), linear spring tangential force with a static/dynamic Coulomb limit, body
// stiffness from Young's modulus and body size, and the elastic energy a contact delivers to each
// body. Header-only: these run once per contact per step inside LIGGGHTS's force loop.
#ifndef CRUSH_MODEL_CONTACT_LAW_H
#define CRUSH_MODEL_CONTACT_LAW_H

#include <algorithm>
#include <cmath>

namespace crush::contact {

// Volume-equivalent diameter of a body of mass m and density rho: the size L of docs/model.md §2.2.
inline double body_size(double mass, double density) {
  return std::cbrt(6.0 * mass / (M_PI * density));
}

// The same for a body one of whose spheres has the given radius: when that sphere is the whole body
// (mass = ρ·π·d³/6, d = 2·radius, as for every plain sphere) the size is d, without the cube root
// that would otherwise cost a quarter of the force loop.
inline double body_size(double mass, double density, double sphere_radius) {
  const double d = 2.0 * sphere_radius;
  const double sphere_mass = density * (M_PI / 6.0) * d * d * d;
  if (std::abs(mass - sphere_mass) <= 1e-12 * sphere_mass) return d;
  return body_size(mass, density);
}

// A body's own spring K_i = E_i·L_i, times the global numerical softening factor.
inline double body_stiffness(double youngs_modulus, double size, double softening) {
  return softening * youngs_modulus * size;
}

// Two springs in series: 1/K = 1/K_a + 1/K_b.
inline double series_stiffness(double ka, double kb) { return ka * kb / (ka + kb); }

// Loading and unloading stiffness of one contact and the residual factor λ (docs/model.md §2.1).
struct NormalLaw {
  double loading_stiffness;    // K_nl
  double unloading_stiffness;  // K_nu = K_nl / e²
  double residual_factor;      // λ: unloading never drops below λ·K_nl·s

  static NormalLaw from_restitution(double loading_stiffness, double restitution,
                                    double residual_factor) {
    return {loading_stiffness, loading_stiffness / (restitution * restitution), residual_factor};
  }
};

// Normal force at overlap s given the previous step's overlap change Δs and force F_prev:
// loading (Δs ≥ 0): min(K_nl·s, F_prev + K_nu·Δs); unloading: max(F_prev + K_nu·Δs, λ·K_nl·s);
// never negative.
inline double hysteretic_normal_force(const NormalLaw &law, double overlap, double overlap_change,
                                      double previous_force) {
  const double elastic = previous_force + law.unloading_stiffness * overlap_change;
  const double force = overlap_change >= 0.0
                           ? std::min(law.loading_stiffness * overlap, elastic)
                           : std::max(elastic, law.residual_factor * law.loading_stiffness * overlap);
  return std::max(force, 0.0);
}

// Friction of one contact: μ_s while it sticks, μ_d once it slides (docs/model.md §2.3).
struct Friction {
  double static_coefficient;
  double dynamic_coefficient;
};

// Tangential spring force (3 components, in the tangent plane) and whether the contact slides.
struct TangentialState {
  double force[3];
  bool sliding;
};

// One step of the tangential spring (docs/model.md §2.3): rotate the previous force into the
// current tangent plane (unit normal n, magnitude kept), add −K_t·v_t·Δt, then cap at μ·F_n. A
// sticking contact starts sliding when the trial force exceeds μ_s·F_n. A sliding one goes on
// sliding while the slip still drives the spring outwards past μ_d·F_n; it sticks again (and holds
// up to μ_s·F_n) once the trial force falls back inside μ_d·F_n or the slip stops or reverses — so
// a contact at rest whose force sits at the dynamic cap (or whose F_n shrank) is sticking, not
// sliding.
inline void tangential_step(TangentialState &state, const double normal[3],
                            const double tangential_velocity[3], double stiffness, double dt,
                            double normal_force, const Friction &friction) {
  double *f = state.force;
  const double fn_dot = f[0] * normal[0] + f[1] * normal[1] + f[2] * normal[2];
  if (fn_dot != 0.0) {  // the tangent plane turned: project, then restore the magnitude
    const double old_square = f[0] * f[0] + f[1] * f[1] + f[2] * f[2];
    for (int k = 0; k < 3; ++k) f[k] -= fn_dot * normal[k];
    const double projected_square = f[0] * f[0] + f[1] * f[1] + f[2] * f[2];
    if (projected_square > 0.0) {
      const double scale = std::sqrt(old_square / projected_square);
      for (int k = 0; k < 3; ++k) f[k] *= scale;
    }
  }
  double outward = 0.0;  // (rotated force)·(spring increment) > 0: the slip loads the spring
  for (int k = 0; k < 3; ++k) {
    const double increment = -stiffness * tangential_velocity[k] * dt;
    outward += f[k] * increment;
    f[k] += increment;
  }

  // Limits compared as squares (F_n ≥ 0); the root only where the force is capped.
  const double trial_square = f[0] * f[0] + f[1] * f[1] + f[2] * f[2];
  const double static_limit = friction.static_coefficient * normal_force;
  const double dynamic_limit = friction.dynamic_coefficient * normal_force;
  if (state.sliding)
    state.sliding = trial_square > dynamic_limit * dynamic_limit && outward > 0.0;
  if (!state.sliding && trial_square > static_limit * static_limit) state.sliding = true;
  if (state.sliding && trial_square > 0.0) {
    const double scale = dynamic_limit / std::sqrt(trial_square);
    for (int k = 0; k < 3; ++k) f[k] *= scale;
  }
}

// Elastic energy a contact stores in one body (docs/model.md §2.4): ½(F_n² + |F_t|²)/K_i'.
inline double contact_energy_share(double normal_force, double tangential_force,
                                   double body_spring) {
  return 0.5 * (normal_force * normal_force + tangential_force * tangential_force) / body_spring;
}

// Stability limit of explicit integration for a mass m on the unloading spring K_nu: 2·√(m/K_nu).
inline double critical_time(double mass, double unloading_stiffness) {
  return 2.0 * std::sqrt(mass / unloading_stiffness);
}

}  // namespace crush::contact

#endif
