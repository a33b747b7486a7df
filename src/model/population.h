// The breakage state of a run (docs/model.md §3): every breakable body with its strength and
// loading cycle, the unresolved fines, the event log, and the bodies waiting to be created or
// removed. It decides damage and breakage from each body's specific contact energy, cuts broken
// bodies into fragments, plans their replacement, checks that a replacement conserves momentum
// and injects no kinetic energy, and writes its whole state for restart files. The simulation
// engine only reports energies and poses and carries out the plans.
#ifndef CRUSH_MODEL_POPULATION_H
#define CRUSH_MODEL_POPULATION_H

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "model/breakage.h"
#include "model/clump.h"
#include "model/ledger.h"
#include "model/loading_cycle.h"
#include "model/polyhedron.h"
#include "model/pose.h"
#include "model/tavares_parameters.h"

namespace crush::tavares {

// Whether the simulation still moves a body. A retired body was taken out because it could no
// longer break or matter (Population::choose_retirements); a lost one left the simulation box. Both
// stay in the product at the place they left.
enum class Fate { simulated, retired, lost };

// When a body may be taken out of the simulation (docs/model.md §3.9): its centre below z =
// below_z and moving down, or slower than rest_speed at two checks in a row. Off when not set.
struct RetirementRules {
  std::optional<double> below_z;  // m
  double rest_speed = 0.0;        // m/s, 0: off
  bool any() const { return below_z.has_value() || rest_speed > 0.0; }
};

// One breakable body: an intact particle or a fragment.
struct Body {
  long long parent = 0;  // 0 for a fed body
  int generation = 0;
  double fracture_energy = 0.0;   // current E_n, J/kg
  double initial_fracture_energy = 0.0;  // E_0 at its birth, J/kg (damage = 1 − E_n/E_0)
  double mass = 0.0;              // kg
  double size = 0.0;              // L, m (volume-equivalent diameter unless given)
  ConvexPolyhedron shape;         // body frame: principal axes, centroid at the origin
  std::vector<Sphere> clump;      // its spheres, body frame
  LoadingCycle cycle;
  int cycles = 0;                 // loading cycles begun (the one on included)
  CycleOnset onset;               // how the last one began
  bool newborn = true;            // its first contact energy still to be seen (fragments)
  long long birth_step = -1;      // step at which it was created in the simulation
  Fate fate = Fate::simulated;
  Pose last_pose;                 // where it left the simulation (retired or lost)
  bool slow = false;              // slower than the rest speed at the last retirement check
};

// A body to create in the simulation. Fed bodies are placed in space; fragments relative to their
// parent's frame until the replacement composes them with the parent's pose.
struct NewBody {
  long long id = 0;
  long long parent = 0;           // 0 for a fed body
  std::vector<Sphere> spheres;    // principal frame
  int held_spheres = 0;           // the last ones carry on contacts of the parent (fragments)
  double mass = 0.0;
  double density = 0.0;
  Eigen::Vector3d moments = Eigen::Vector3d::Zero();  // principal moments of inertia
  Pose pose;                      // in space (fed) or in the parent frame (fragment)
  Pose in_space;                  // where it would be now, for outputs written before creation
  int atom_type = 0;              // material type of a fed body; fragments take their parent's
};

// What the contacts delivered to one body in this step.
struct BodyContact {
  double energy = 0.0;            // elastic energy summed over its contacts, J
  double largest_force = 0.0;     // N
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // where the largest force acts, space
  std::vector<HeldContact> held;  // per sphere in contact, its largest contact (space frame)
  std::vector<Plane> walls;       // walls within its reach (space frame, BreakingBody::walls)
  std::vector<Sphere> neighbours; // other bodies' spheres within reach (space frame, grown)
};

// Mass, linear momentum and kinetic energy (translation + rotation) of a set of bodies, as the
// simulation has them.
struct Motion {
  double mass = 0.0;
  Eigen::Vector3d momentum = Eigen::Vector3d::Zero();
  double kinetic_energy = 0.0;
  Motion &operator+=(const Motion &o) {
    mass += o.mass;
    momentum += o.momentum;
    kinetic_energy += o.kinetic_energy;
    return *this;
  }
};

// What the simulation does at the next exchange: remove the parents' atoms (all of them first),
// then create the new bodies.
struct ReplacementPlan {
  std::vector<long long> remove;
  std::vector<NewBody> create;    // fragments already placed in space
};

// A body that just broke, for the run's log.
struct BreakageReport {
  long long id = 0;
  int generation = 0;
  double size = 0.0, energy = 0.0, strength = 0.0, t10 = 0.0, fines_mass = 0.0;
  int fragments = 0, unsimulated = 0;
  int carried_contacts = 0, dropped_contacts = 0;
};

class Population {
 public:
  Population() = default;
  Population(Parameters parameters, FragmentOptions options, long long seed);

  // A fed particle: its shape in any frame, placed by `pose` (that frame in space), its clump
  // `spheres` spheres built by `clump`. The body is created at the next exchange; returns its id.
  long long feed(const ConvexPolyhedron &shape, double density, int spheres, int atom_type,
                 const Pose &pose, ClumpMethod clump = ClumpMethod::cover);
  // A sphere of the simulation that becomes a body (the polyhedron inscribed in it, size its
  // diameter). It exists already; returns its id.
  long long adopt_sphere(double radius, double mass);

  // Follows every body's loading cycle with this step's contacts (bodies without an entry had
  // none): damages bodies whose sub-critical cycle ended and returns the ids that break now and
  // those whose cycle began now (note_onset wants them before they break).
  struct CycleStep {
    std::vector<long long> breaking, started;
  };
  CycleStep follow_cycles(const std::map<long long, BodyContact> &contacts, long long step,
                          double time, bool breakable);
  // The onset of a cycle that follow_cycles said began: the body's velocity now and its contacts
  // of this step (BodyContact::held); the events of the cycle carry it (BreakageEvent::onset).
  void note_onset(long long id, const Eigen::Vector3d &velocity, const BodyContact &contact, double time);
  // Breaks a body that follow_cycles named, at its pose now with its contacts of this step:
  // fragments and fines wait for the replacement; the fragments whose cells hold a contact go on
  // touching its partner. The impact point that gathers the small cells is the deepest point of
  // the contact with the largest force. Throws std::invalid_argument when it cannot break.
  BreakageReport break_body(long long id, const Pose &pose, const BodyContact &contact,
                            long long step, double time);

  // Bodies waiting for the next exchange (fed ones and fragments).
  const std::vector<NewBody> &pending() const { return pending_; }
  bool replacement_pending() const { return !pending_.empty() || !doomed_.empty(); }
  // Bodies whose poses the replacement needs (the parents it replaces).
  std::vector<long long> parents_to_replace() const;
  // The plan for the parents at these poses; places the fines of those parents too.
  ReplacementPlan plan_replacement(const std::map<long long, Pose> &parent_poses);
  // After the plan was carried out at `step`: the parents' motion as the simulation had it and
  // their fragments' as it has it now (fines are added here). Records the conservation errors.
  void replacement_done(long long step, const std::map<long long, Motion> &parents_before,
                        const std::map<long long, Motion> &fragments_after);

  // Simulated bodies (not waiting for their replacement) that the rules take out now, with their
  // poses now; remembers which were slow for the next check.
  std::vector<long long> choose_retirements(const std::map<long long, Pose> &poses,
                                            const RetirementRules &rules);
  // Takes a simulated body out of the simulation, at its pose and motion as the simulation had it
  // when it removed the body (their kinetic and potential energy leave with it).
  void retire(long long id, Fate fate, const Pose &pose, const Motion &motion);
  int count(Fate fate) const;

  // The ledger (bodies at `poses`, pending ones where they will appear, fines), shapes and events.
  Ledger ledger(const std::map<long long, Pose> &poses, double time,
                const std::vector<std::pair<std::string, std::string>> &labels);
  BodyShapes shapes() const;
  const std::vector<BreakageEvent> &events() const { return events_; }

  const std::map<long long, Body> &bodies() const { return bodies_; }
  const Body *find(long long id) const;
  int breakage_events() const { return breakage_events_; }
  int damage_events() const { return damage_events_; }
  double fines_mass() const;
  double total_mass() const;  // bodies and fines; constant
  double feed_mass() const { return feed_mass_; }
  double largest_momentum_error() const { return momentum_error_; }  // relative
  double largest_energy_gain() const { return energy_gain_; }        // relative, ≤ 0 when none
  // Energy budget (docs/model.md §8), summed over the replacements so far: the kinetic energy
  // (translation + rotation) that left the simulation with the fines, i.e. the parents' as the
  // simulation had it minus their fragments' (J), and the first moment Σ m·x of the fines at the
  // place they left (kg·m; their potential energy is −g·moment).
  double fines_kinetic_energy() const { return fines_kinetic_energy_; }
  const Eigen::Vector3d &fines_moment() const { return fines_moment_; }
  // The same for the bodies retired or lost so far, at the place they left.
  double departed_kinetic_energy() const { return departed_kinetic_energy_; }
  const Eigen::Vector3d &departed_moment() const { return departed_moment_; }
  double largest_bound() const { return max_bound_; }  // largest vertex distance from a centre, m
  double largest_sphere() const { return max_sphere_radius_; }
  long long seed() const { return seed_; }
  const Parameters &parameters() const { return parameters_; }

  // The whole state as numbers (restart files) and back. restore throws std::runtime_error on a
  // record of another version or a truncated one.
  std::vector<double> serialise() const;
  void restore(const std::vector<double> &state);

 private:
  // Fines of a parent broken this step, placed at the parent's pose when it is replaced.
  struct PendingFines {
    long long parent = 0;
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // centroid of the pieces' cells, parent frame
    size_t row = 0;                                    // its row in fines_
  };

  long long add_body(long long parent, int generation, const ConvexPolyhedron &shape, double mass,
                     const std::vector<Sphere> &clump, double size = 0.0);
  void damage(long long id, Body &body, long long step, double time);
  BreakageEvent new_event(EventKind kind, long long id, const Body &body, double e_c,
                          long long step, double time) const;
  void add_fines(long long id, const Body &body, double mass, double size,
                 const Eigen::Vector3d &offset);

  Parameters parameters_;
  FragmentOptions options_;
  long long seed_ = 1;
  std::map<long long, Body> bodies_;
  std::vector<LedgerRow> fines_;
  std::vector<BreakageEvent> events_;
  std::vector<NewBody> pending_;
  std::vector<long long> doomed_;
  std::vector<PendingFines> pending_fines_;
  std::map<long long, Motion> fines_motion_;  // fines of the parents being replaced
  std::map<long long, Pose> replaced_poses_;  // poses of the parents being replaced
  long long next_id_ = 1;
  double feed_mass_ = 0.0, feed_size_ = 0.0;
  int breakage_events_ = 0, damage_events_ = 0;
  double momentum_error_ = 0.0, energy_gain_ = 0.0;
  double fines_kinetic_energy_ = 0.0;
  Eigen::Vector3d fines_moment_ = Eigen::Vector3d::Zero();
  double departed_kinetic_energy_ = 0.0;
  Eigen::Vector3d departed_moment_ = Eigen::Vector3d::Zero();
  double max_bound_ = 0.0, max_sphere_radius_ = 0.0;
  // Sieve size and principal dimensions, computed once per body when first written.
  std::map<long long, std::pair<double, Eigen::Vector3d>> sieve_cache_;
};

}  // namespace crush::tavares

#endif
