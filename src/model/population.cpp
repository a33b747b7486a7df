#include "model/population.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <stdexcept>

#include "model/body_random.h"
#include "model/damage.h"
#include "model/strength.h"

namespace crush::tavares {

namespace {

Eigen::Matrix3d right_handed(Eigen::Matrix3d axes) {
  if (axes.determinant() < 0.0) axes.col(2) = -axes.col(2);
  return axes;
}

// Contacts in a fixed order whichever rank reported which sphere: largest force first, equal
// forces by their point, lexicographically.
bool stronger(const HeldContact &a, const HeldContact &b) {
  if (a.force != b.force) return a.force > b.force;
  return std::lexicographical_compare(a.point.data(), a.point.data() + 3, b.point.data(), b.point.data() + 3);
}

}  // namespace

Population::Population(Parameters parameters, FragmentOptions options, long long seed)
    : parameters_(std::move(parameters)), options_(options), seed_(seed) {
  parameters_.validate();
  if (options_.single_sphere_size < 0.0)
    throw std::invalid_argument("keyword single_sphere_size must be >= 0");
  if (options_.impact_concentration < 0.0)
    throw std::invalid_argument("keyword impact_concentration must be >= 0");
}

long long Population::add_body(long long parent, int generation, const ConvexPolyhedron &shape,
                               double mass, const std::vector<Sphere> &clump, double size) {
  const long long id = next_id_++;
  Body body;
  body.parent = parent;
  body.generation = generation;
  body.mass = mass;
  body.shape = shape;
  body.clump = clump;
  max_bound_ = std::max(max_bound_, shape.reach());
  for (const Sphere &sphere : clump) max_sphere_radius_ = std::max(max_sphere_radius_, sphere.radius);
  if (generation == 0 && parent == 0) body.newborn = false;  // fed bodies inherit nothing
  body.size = size > 0.0 ? size : volume_equivalent_size(shape.volume());
  const StrengthDistribution strength(parameters_, body.size);
  body.fracture_energy = strength.sample(body_quantile(seed_, id, generation));
  body.initial_fracture_energy = body.fracture_energy;
  bodies_.emplace(id, std::move(body));
  return id;
}

long long Population::feed(const ConvexPolyhedron &shape, double density, int spheres,
                           int atom_type, const Pose &pose, ClumpMethod method) {
  const MassProperties mp = shape.mass_properties(density);
  const Eigen::Matrix3d axes = right_handed(mp.principal_axes);
  const ConvexPolyhedron principal =
      shape.transformed(axes.transpose(), -axes.transpose() * mp.centroid);
  // Nothing touches a fed body: a surface clump may reach out of it (docs/model.md §3.10).
  const std::vector<Sphere> clump = fill_by(method, principal, spheres, nullptr, Reach::out);
  NewBody body;
  body.id = add_body(0, 0, principal, mp.mass, clump);
  feed_mass_ += mp.mass;
  feed_size_ = std::max(feed_size_, bodies_.at(body.id).size);
  body.spheres = clump;
  body.mass = mp.mass;
  body.density = density;
  body.moments = mp.principal_moments;
  body.atom_type = atom_type;
  body.pose.centre = pose.centre + pose.rotation * mp.centroid;
  body.pose.rotation = pose.rotation * axes;
  body.pose.velocity = pose.velocity;
  body.pose.omega = pose.omega;
  body.in_space = body.pose;
  pending_.push_back(std::move(body));
  return pending_.back().id;
}

long long Population::adopt_sphere(double radius, double mass) {
  const long long id = add_body(0, 0, inscribed_polyhedron(radius), mass,
                                {{Eigen::Vector3d::Zero(), radius}}, 2.0 * radius);
  feed_mass_ += mass;
  feed_size_ = std::max(feed_size_, bodies_.at(id).size);
  return id;
}

Population::CycleStep Population::follow_cycles(const std::map<long long, BodyContact> &contacts,
                                               long long step, double time, bool breakable) {
  CycleStep out;
  using Verdict = LoadingCycle::Verdict;
  for (auto &[id, body] : bodies_) {
    if (body.fate != Fate::simulated) continue;
    const auto contact = contacts.find(id);
    const bool touching = contact != contacts.end();
    if (!touching && !body.cycle.loading()) {
      body.cycle.free();
      continue;
    }
    const double e_c = touching ? contact->second.energy / body.mass : 0.0;
    // Fragments: see LoadingCycle::inherit. The energy of a fragment's first step in contact is
    // inherited: a contact it carries on from its parent may be seen a few steps after its birth
    // (a mesh wall's neighbour list of new spheres), and a contact that it makes itself starts at
    // an overlap of one step of approach, with next to no energy.
    if (body.newborn && touching) {
      if (parameters_.inherited == InheritedEnergy::discount) body.cycle.inherit(e_c);
      body.newborn = false;
    }
    const bool was_loading = body.cycle.loading();
    const Verdict verdict = body.cycle.update(e_c, body.fracture_energy, parameters_.e_min, breakable);
    if (!was_loading && (body.cycle.loading() || verdict == Verdict::breaks)) {
      ++body.cycles;
      body.onset = CycleOnset{};
      out.started.push_back(id);
    }
    switch (verdict) {
      case Verdict::breaks: out.breaking.push_back(id); break;
      case Verdict::ended: damage(id, body, step, time); break;
      case Verdict::none: break;
    }
  }
  return out;
}

void Population::note_onset(long long id, const Eigen::Vector3d &velocity, const BodyContact &contact,
                            double time) {
  const auto found = bodies_.find(id);
  if (found == bodies_.end()) throw std::invalid_argument("body " + std::to_string(id) + " is not tracked");
  const auto largest = std::min_element(contact.held.begin(), contact.held.end(), stronger);
  if (largest != contact.held.end())  // else (no contact geometry) the onset stays unknown
    found->second.onset = CycleOnset::at(time, velocity, largest->point, largest->normal, largest->wall);
}

BreakageEvent Population::new_event(EventKind kind, long long id, const Body &body, double e_c,
                                    long long step, double time) const {
  BreakageEvent event;
  event.time = time;
  event.step = step;
  event.kind = kind;
  event.id = id;
  event.generation = body.generation;
  event.size = body.size;
  event.e_c = e_c;
  event.energy_before = body.fracture_energy;
  event.e_loaded = body.cycle.loaded();
  event.e_jump = body.cycle.largest_rise();
  event.e_inherited = body.cycle.inherited();
  event.cycle = body.cycles;
  event.onset = body.onset;
  return event;
}

// End of a sub-critical loading cycle: E_n = E_{n-1}(1 − D*) (docs/model.md §3.3).
void Population::damage(long long id, Body &body, long long step, double time) {
  const double peak = body.cycle.peak();
  BreakageEvent event = new_event(EventKind::damage, id, body, peak, step, time);
  body.cycle.reset();
  if (peak < parameters_.e_min || peak >= body.fracture_energy) return;
  event.damage = solve_damage(peak / body.fracture_energy, parameters_.gamma);
  body.fracture_energy =
      next_fracture_energy(body.fracture_energy, peak, parameters_.gamma, parameters_.e_min);
  event.energy_after = body.fracture_energy;
  events_.push_back(event);
  ++damage_events_;
}

void Population::add_fines(long long id, const Body &body, double mass, double size,
                           const Eigen::Vector3d &offset) {
  LedgerRow row;
  row.kind = LedgerKind::fines;
  row.id = id;
  row.parent = body.parent;
  row.generation = body.generation;
  row.mass = mass;
  row.volume = mass * body.shape.volume() / body.mass;
  row.d_eq = row.d_sieve = row.a = row.b = row.c = size;
  pending_fines_.push_back({id, offset, fines_.size()});
  fines_.push_back(row);
}

BreakageReport Population::break_body(long long id, const Pose &pose, const BodyContact &contact,
                                      long long step, double time) {
  const auto found = bodies_.find(id);
  if (found == bodies_.end())
    throw std::invalid_argument("body " + std::to_string(id) + " is not tracked");
  const Body body = found->second;
  BreakingBody breaking;
  breaking.id = id;
  breaking.generation = body.generation;
  breaking.shape = body.shape;
  breaking.mass = body.mass;
  breaking.fracture_energy = body.fracture_energy;
  breaking.breakage_energy = body.cycle.energy();
  breaking.clump = body.clump;
  breaking.size = body.size;
  const auto to_body = [&](const Eigen::Vector3d &x) {
    return Eigen::Vector3d(pose.rotation.transpose() * (x - pose.centre));
  };
  breaking.impact = to_body(contact.point);
  std::vector<HeldContact> held_contacts = contact.held;
  std::sort(held_contacts.begin(), held_contacts.end(), stronger);
  double largest = 0.0;
  for (const HeldContact &held : held_contacts) {
    HeldContact c = held;
    c.point = to_body(held.point);
    c.normal = pose.rotation.transpose() * held.normal;
    breaking.contacts.push_back(c);
    if (held.force > largest) {
      largest = held.force;
      breaking.impact = c.point;
    }
  }
  for (const Plane &wall : contact.walls)  // n·x = d with x = c + R·x_b
    breaking.walls.push_back({pose.rotation.transpose() * wall.normal, wall.offset - wall.normal.dot(pose.centre)});
  for (const Sphere &s : contact.neighbours) breaking.neighbours.push_back({to_body(s.centre), s.radius});
  const BreakageOutcome outcome = tavares::break_body(parameters_, options_, breaking, seed_);

  for (const FragmentBody &f : outcome.fragments) {
    NewBody fragment;
    fragment.parent = id;
    fragment.id = add_body(id, body.generation + 1, f.shape, f.mass, f.spheres);
    fragment.spheres = f.spheres;
    fragment.held_spheres = f.held_contacts;
    fragment.mass = f.mass;
    fragment.density = f.density;
    fragment.moments = f.moments;
    fragment.pose.centre = f.offset;
    fragment.pose.rotation = f.axes;
    fragment.in_space = pose.compose(fragment.pose);
    pending_.push_back(std::move(fragment));
  }
  const std::vector<double> bins = outcome.fines.bin_masses();
  for (size_t k = 0; k < bins.size(); ++k)
    if (bins[k] > 0.0) add_fines(id, body, bins[k], outcome.fines.sizes[k], outcome.fines_offset);
  for (const FragmentBody &f : outcome.unsimulated) add_fines(id, body, f.mass, f.size, f.offset);

  BreakageEvent event = new_event(EventKind::breakage, id, body, breaking.breakage_energy, step, time);
  event.t10 = outcome.t10;
  for (const HeldContact &c : breaking.contacts) ++(c.wall ? event.wall_contacts : event.body_contacts);
  event.fragments = static_cast<int>(outcome.fragments.size());
  event.fines_mass = outcome.fines.mass;
  for (const FragmentBody &f : outcome.unsimulated) event.fines_mass += f.mass;
  events_.push_back(event);
  ++breakage_events_;

  bodies_.erase(id);
  sieve_cache_.erase(id);
  doomed_.push_back(id);

  BreakageReport report;
  report.id = id;
  report.generation = body.generation;
  report.size = body.size;
  report.energy = breaking.breakage_energy;
  report.strength = body.fracture_energy;
  report.t10 = outcome.t10;
  report.fines_mass = event.fines_mass;
  report.fragments = event.fragments;
  report.unsimulated = static_cast<int>(outcome.unsimulated.size());
  report.carried_contacts = outcome.carried_contacts;
  report.dropped_contacts = outcome.dropped_contacts;
  return report;
}

std::vector<long long> Population::parents_to_replace() const {
  std::vector<long long> parents = doomed_;
  for (const NewBody &b : pending_)
    if (b.parent) parents.push_back(b.parent);
  return parents;
}

ReplacementPlan Population::plan_replacement(const std::map<long long, Pose> &parent_poses) {
  const auto pose_of = [&](long long parent) -> const Pose & {
    const auto it = parent_poses.find(parent);
    if (it == parent_poses.end())
      throw std::runtime_error("no pose for the broken body " + std::to_string(parent));
    return it->second;
  };
  // Fines leave with the parent's rigid-body velocity at their cells' centroid.
  for (const PendingFines &f : pending_fines_) {
    const Pose at = pose_of(f.parent).compose({f.offset});
    LedgerRow &row = fines_[f.row];
    row.position = at.centre;
    row.velocity = at.velocity;
    Motion &m = fines_motion_[f.parent];
    m.mass += row.mass;
    m.momentum += row.mass * row.velocity;
    m.kinetic_energy += 0.5 * row.mass * row.velocity.squaredNorm();
    fines_moment_ += row.mass * row.position;
  }
  pending_fines_.clear();

  ReplacementPlan plan;
  plan.remove = doomed_;
  for (const long long id : doomed_) replaced_poses_[id] = pose_of(id);
  for (const NewBody &b : pending_) {
    NewBody placed = b;
    if (b.parent) {
      placed.pose = pose_of(b.parent).compose(b.pose);
      placed.in_space = placed.pose;
    }
    plan.create.push_back(std::move(placed));
  }
  return plan;
}

void Population::replacement_done(long long step, const std::map<long long, Motion> &parents_before,
                                  const std::map<long long, Motion> &fragments_after) {
  for (const auto &[id, before] : parents_before) {
    Motion after;
    if (const auto f = fragments_after.find(id); f != fragments_after.end()) after += f->second;
    fines_kinetic_energy_ += before.kinetic_energy - after.kinetic_energy;  // what left with fines
    if (const auto f = fines_motion_.find(id); f != fines_motion_.end()) after += f->second;
    // Momentum scale of the body's motion: its mass times the speed of its fastest point.
    double reach = 0.0;
    if (const auto p = replaced_poses_.find(id); p != replaced_poses_.end())
      reach = p->second.velocity.norm() + p->second.omega.norm() * max_bound_;
    const double scale = std::max(before.mass * reach, 1e-300);
    momentum_error_ = std::max(momentum_error_, (after.momentum - before.momentum).norm() / scale);
    energy_gain_ = std::max(energy_gain_, (after.kinetic_energy - before.kinetic_energy) /
                                              std::max(before.kinetic_energy, 1e-300));
  }
  for (const NewBody &b : pending_)
    if (const auto it = bodies_.find(b.id); it != bodies_.end()) it->second.birth_step = step;
  pending_.clear();
  doomed_.clear();
  fines_motion_.clear();
  replaced_poses_.clear();
}

const Body *Population::find(long long id) const {
  const auto it = bodies_.find(id);
  return it == bodies_.end() ? nullptr : &it->second;
}

double Population::fines_mass() const {
  double mass = 0.0;
  for (const LedgerRow &row : fines_) mass += row.mass;
  return mass;
}

double Population::total_mass() const {
  double mass = fines_mass();
  for (const auto &[id, body] : bodies_) mass += body.mass;
  return mass;
}

Ledger Population::ledger(const std::map<long long, Pose> &poses, double time,
                          const std::vector<std::pair<std::string, std::string>> &labels) {
  Ledger ledger;
  ledger.header.feed_mass = feed_mass_;
  ledger.header.feed_size = feed_size_;
  ledger.header.seed = seed_;
  ledger.header.time = time;
  ledger.header.min_size = parameters_.min_size;
  for (const auto &[key, value] : labels) ledger.header.set(key, value);
  std::map<long long, const Pose *> pending_poses;
  for (const NewBody &b : pending_) pending_poses[b.id] = &b.in_space;
  for (const auto &[id, body] : bodies_) {
    auto cached = sieve_cache_.find(id);
    if (cached == sieve_cache_.end())
      cached = sieve_cache_
                   .emplace(id, std::make_pair(body.shape.sieve_size(),
                                               body.shape.principal_dimensions()))
                   .first;
    LedgerRow row;
    row.id = id;
    row.parent = body.parent;
    row.generation = body.generation;
    row.mass = body.mass;
    row.volume = body.shape.volume();
    row.d_eq = body.size;
    row.d_sieve = cached->second.first;
    row.a = cached->second.second[0];
    row.b = cached->second.second[1];
    row.c = cached->second.second[2];
    row.kind = body.fate == Fate::retired ? LedgerKind::retired
               : body.fate == Fate::lost  ? LedgerKind::lost
                                          : LedgerKind::body;
    const Pose *pose = nullptr;
    if (body.fate != Fate::simulated) pose = &body.last_pose;
    else if (const auto now = poses.find(id); now != poses.end()) pose = &now->second;
    else if (const auto soon = pending_poses.find(id); soon != pending_poses.end())
      pose = soon->second;  // created at the next exchange
    if (pose) {
      row.position = pose->centre;
      row.velocity = pose->velocity;
      row.orientation = Eigen::Quaterniond(pose->rotation).normalized();
    }
    ledger.rows.push_back(row);
  }
  ledger.rows.insert(ledger.rows.end(), fines_.begin(), fines_.end());
  for (const auto &[fate, key] : {std::pair{Fate::retired, "retired"}, std::pair{Fate::lost, "lost"}})
    if (const int n = count(fate); n > 0) ledger.header.set(key, std::to_string(n));
  return ledger;
}

std::vector<long long> Population::choose_retirements(const std::map<long long, Pose> &poses,
                                                     const RetirementRules &rules) {
  std::vector<long long> chosen;
  for (const auto &[id, pose] : poses) {
    const auto it = bodies_.find(id);
    if (it == bodies_.end() || it->second.fate != Fate::simulated) continue;
    if (std::find(doomed_.begin(), doomed_.end(), id) != doomed_.end()) continue;
    Body &body = it->second;
    const bool below = rules.below_z && pose.centre.z() < *rules.below_z && pose.velocity.z() <= 0.0;
    const double reach = body.shape.reach();  // farthest point of the body from its centre of mass
    const double speed = pose.velocity.norm() + pose.omega.norm() * reach;
    const bool slow = rules.rest_speed > 0.0 && speed < rules.rest_speed;
    if (below || (slow && body.slow)) chosen.push_back(id);
    body.slow = slow;
  }
  return chosen;
}

void Population::retire(long long id, Fate fate, const Pose &pose, const Motion &motion) {
  Body &body = bodies_.at(id);
  if (body.fate != Fate::simulated || fate == Fate::simulated)
    throw std::invalid_argument("body " + std::to_string(id) + " is not in the simulation");
  body.fate = fate;
  body.last_pose = pose;
  departed_kinetic_energy_ += motion.kinetic_energy;
  departed_moment_ += motion.mass * pose.centre;
}

int Population::count(Fate fate) const {
  return static_cast<int>(std::count_if(bodies_.begin(), bodies_.end(),
                                        [fate](const auto &b) { return b.second.fate == fate; }));
}

BodyShapes Population::shapes() const {
  BodyShapes shapes;
  for (const auto &[id, body] : bodies_) shapes[id] = body.shape.vertices();
  return shapes;
}

}  // namespace crush::tavares
