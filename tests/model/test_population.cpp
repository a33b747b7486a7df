// The breakage state machine: loading cycles, damage and breakage decisions, replacement plans,
// conservation at replacement and the restart record.
#include "model/population.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "model/damage.h"
#include "model/strength.h"

namespace crush::tavares {
namespace {

const ConvexPolyhedron kBox = ConvexPolyhedron::box({-0.012, -0.009, -0.006}, {0.012, 0.009, 0.006});

Population population(double min_size = 2e-3) {
  Parameters p;
  p.min_size = min_size;
  return Population(p, FragmentOptions{}, 7);
}

// A fed body created at step 0, at rest at the origin.
long long fed_body(Population &pop, const Pose &pose = {}) {
  const long long id = pop.feed(kBox, 2700.0, 8, 1, pose);
  const ReplacementPlan plan = pop.plan_replacement({});
  EXPECT_TRUE(plan.remove.empty());
  EXPECT_EQ(plan.create.size(), 1u);
  pop.replacement_done(0, {}, {});
  return id;
}

std::map<long long, BodyContact> contact(long long id, double specific_energy, double mass,
                                         const Eigen::Vector3d &point = {0.012, 0.0, 0.0}) {
  BodyContact c;
  c.energy = specific_energy * mass;
  c.largest_force = 1.0;
  c.point = point;
  return {{id, c}};
}

// The motion of a plan's new bodies as a simulation would have them (rigid motion composed).
std::map<long long, Motion> motion_of(const ReplacementPlan &plan) {
  std::map<long long, Motion> out;
  for (const NewBody &b : plan.create) {
    Motion &m = out[b.parent];
    m.mass += b.mass;
    m.momentum += b.mass * b.pose.velocity;
    const Eigen::Vector3d w = b.pose.rotation.transpose() * b.pose.omega;
    m.kinetic_energy += 0.5 * b.mass * b.pose.velocity.squaredNorm() +
                        0.5 * w.dot(b.moments.cwiseProduct(w));
  }
  return out;
}

// The surface-reaching clump changes the contact shape only: mass, centre and inertia are the
// polyhedron's either way.
TEST(Population, FedBodyOfASurfaceClumpHasThePolyhedronsMassAndInertia) {
  Population pop = population();
  Pose pose;
  pose.centre = {0.1, 0.2, 0.3};
  const long long cover = pop.feed(kBox, 2700.0, 20, 1, pose);
  const long long surface = pop.feed(kBox, 2700.0, 20, 1, pose, ClumpMethod::surface);
  ASSERT_EQ(pop.pending().size(), 2u);
  const NewBody &a = pop.pending()[0], &b = pop.pending()[1];
  EXPECT_EQ(a.id, cover);
  EXPECT_EQ(b.id, surface);
  const MassProperties exact = kBox.mass_properties(2700.0);
  for (const NewBody *body : {&a, &b}) {
    EXPECT_NEAR(body->mass, exact.mass, 1e-12 * exact.mass);
    EXPECT_TRUE(body->moments.isApprox(exact.principal_moments, 1e-12));
    EXPECT_TRUE(body->pose.centre.isApprox(pose.centre, 1e-12));
  }
  EXPECT_LE(b.spheres.size(), 20u);
  const ConvexPolyhedron &principal = pop.bodies().at(surface).shape;
  EXPECT_LT(clump_quality(principal, b.spheres).largest_surface_gap,
            clump_quality(principal, a.spheres).largest_surface_gap);
}

TEST(Population, FedBodyHasTheMassOfItsShapeAndAStrengthFromItsSizeDistribution) {
  Population pop = population();
  const long long id = fed_body(pop);
  const Body &body = *pop.find(id);
  EXPECT_NEAR(body.mass, 2700.0 * kBox.volume(), 1e-15);
  EXPECT_DOUBLE_EQ(pop.feed_mass(), body.mass);
  EXPECT_NEAR(body.size, std::cbrt(6.0 * kBox.volume() / M_PI), 1e-15);
  const StrengthDistribution strength(pop.parameters(), body.size);
  EXPECT_GT(body.fracture_energy, 0.0);
  EXPECT_LT(body.fracture_energy, strength.emax());
  EXPECT_EQ(body.birth_step, 0);
}

TEST(Population, SubCriticalCycleDamagesByTheTavaresLaw) {
  Population pop = population();
  const long long id = fed_body(pop);
  const double mass = pop.find(id)->mass, before = pop.find(id)->fracture_energy;
  const double peak = 0.6 * before;
  for (double e : {0.2 * peak, peak, 0.5 * peak})  // loading to the peak, unloading
    EXPECT_TRUE(pop.follow_cycles(contact(id, e, mass), 1, 0.0, true).breaking.empty());
  EXPECT_TRUE(pop.events().empty());  // the cycle has not ended yet
  EXPECT_TRUE(pop.follow_cycles({}, 2, 1e-6, true).breaking.empty());
  ASSERT_EQ(pop.events().size(), 1u);
  const BreakageEvent &event = pop.events()[0];
  EXPECT_EQ(event.kind, EventKind::damage);
  EXPECT_DOUBLE_EQ(event.e_c, peak);
  // D* solves D = [2γ/(2γ − 5D + 5) · e/E]^(2γ/5) and E_n = E_{n−1}(1 − D*).
  const double g = pop.parameters().gamma, d = event.damage;
  EXPECT_NEAR(d, std::pow(2.0 * g / (2.0 * g - 5.0 * d + 5.0) * 0.6, 2.0 * g / 5.0), 1e-12);
  EXPECT_NEAR(pop.find(id)->fracture_energy, before * (1.0 - d), 1e-9 * before);
  EXPECT_EQ(pop.damage_events(), 1);
}

// Each loading cycle is counted when its e_c reaches e_min, and its events carry the number and
// the onset: a body moving at 3 m/s along (1, 0, -1)/√2 onto a floor (normal from the body
// toward it -z) meets it at 45°.
TEST(Population, EventsCarryTheNumberAndTheOnsetOfTheirCycle) {
  Population pop = population();
  const long long id = fed_body(pop);
  const double mass = pop.find(id)->mass, strength = pop.find(id)->fracture_energy;
  const double e_min = pop.parameters().e_min;
  const Eigen::Vector3d velocity = 3.0 * Eigen::Vector3d(1.0, 0.0, -1.0).normalized();
  auto touch = [&](double e) {
    auto c = contact(id, e, mass, {0.3, 0.4, -0.006});
    HeldContact held;
    held.point = {0.3, 0.4, -0.006};
    held.normal = -Eigen::Vector3d::UnitZ();
    held.force = 5.0;
    held.wall = true;
    HeldContact weaker = held;
    weaker.force = 1.0;
    weaker.normal = Eigen::Vector3d::UnitX();
    weaker.wall = false;
    c[id].held = {weaker, held};
    return c;
  };
  // Below e_min nothing begins; at e_min the first cycle does, once.
  EXPECT_TRUE(pop.follow_cycles(touch(0.5 * e_min), 1, 1e-6, true).started.empty());
  auto step = pop.follow_cycles(touch(2.0 * e_min), 2, 2e-6, true);
  ASSERT_EQ(step.started, std::vector<long long>{id});
  pop.note_onset(id, velocity, touch(2.0 * e_min).at(id), 2e-6);
  EXPECT_TRUE(pop.follow_cycles(touch(0.3 * strength), 3, 3e-6, true).started.empty());
  pop.follow_cycles({}, 4, 4e-6, true);  // the cycle ends: a damage event
  ASSERT_EQ(pop.events().size(), 1u);
  const BreakageEvent damage = pop.events()[0];  // a copy: the log grows below
  EXPECT_EQ(damage.cycle, 1);
  EXPECT_DOUBLE_EQ(damage.onset.time, 2e-6);
  EXPECT_NEAR(damage.onset.speed, 3.0, 1e-12);
  EXPECT_NEAR(damage.onset.angle_deg, 45.0, 1e-9);
  EXPECT_TRUE(damage.onset.wall);
  EXPECT_NEAR(damage.onset.radius(), 0.5, 1e-12);
  // The second cycle breaks the body at its first step: it begins and breaks at once.
  step = pop.follow_cycles(touch(1.5 * strength), 5, 5e-6, true);
  EXPECT_EQ(step.started, std::vector<long long>{id});
  EXPECT_EQ(step.breaking, std::vector<long long>{id});
  const Eigen::Vector3d head_on = -7.0 * Eigen::Vector3d::UnitZ();
  pop.note_onset(id, head_on, touch(1.5 * strength).at(id), 5e-6);
  Pose pose;
  pop.break_body(id, pose, touch(1.5 * strength).at(id), 5, 5e-6);
  const BreakageEvent breakage = pop.events().back();
  EXPECT_EQ(breakage.kind, EventKind::breakage);
  EXPECT_EQ(breakage.cycle, 2);
  EXPECT_NEAR(breakage.onset.speed, 7.0, 1e-12);
  EXPECT_NEAR(breakage.onset.angle_deg, 0.0, 1e-6);
  // The state record keeps them.
  Population copy = population();
  copy.restore(pop.serialise());
  EXPECT_EQ(copy.events().back().cycle, 2);
  EXPECT_DOUBLE_EQ(copy.events().back().onset.speed, breakage.onset.speed);
  EXPECT_DOUBLE_EQ(copy.events().front().onset.angle_deg, damage.onset.angle_deg);
}

TEST(Population, BreaksAboveItsFractureEnergyIntoFragmentsThatConserveMassAndMomentum) {
  Population pop = population();
  Pose pose;
  pose.centre = {0.1, 0.2, 0.3};
  pose.rotation = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  pose.velocity = {3.0, -1.0, 0.5};
  pose.omega = {100.0, -40.0, 250.0};
  const long long id = fed_body(pop, pose);
  const Body parent = *pop.find(id);
  const double e_b = 1.01 * parent.fracture_energy;
  const auto contacts = contact(id, e_b, parent.mass, pose.centre + pose.rotation * Eigen::Vector3d(0.012, 0, 0));
  const std::vector<long long> breaking = pop.follow_cycles(contacts, 5, 1e-5, true).breaking;
  ASSERT_EQ(breaking, std::vector<long long>{id});
  const BreakageReport report = pop.break_body(id, pose, contacts.at(id), 5, 1e-5);
  EXPECT_EQ(pop.find(id), nullptr);
  EXPECT_DOUBLE_EQ(report.energy, e_b);
  // t10 = A [1 − exp(−b′ e_b / E50b)] with E50b = P⁻¹(P(e_b)/2) (t10_norm e50b, the default).
  const StrengthDistribution strength(pop.parameters(), parent.size);
  const double e50b = strength.quantile(strength.cdf(e_b) / 2.0);
  const Parameters &p = pop.parameters();
  EXPECT_NEAR(report.t10, p.A * (1.0 - std::exp(-p.b_prime * e_b / e50b)), 1e-9);
  ASSERT_EQ(pop.events().back().kind, EventKind::breakage);
  EXPECT_DOUBLE_EQ(pop.events().back().t10, report.t10);

  ASSERT_EQ(pop.parents_to_replace().front(), id);
  const ReplacementPlan plan = pop.plan_replacement({{id, pose}});
  ASSERT_EQ(plan.remove, std::vector<long long>{id});
  ASSERT_EQ(static_cast<int>(plan.create.size()), report.fragments);
  for (const NewBody &b : plan.create) {
    const Body &fragment = *pop.find(b.id);
    EXPECT_EQ(fragment.parent, id);
    EXPECT_EQ(fragment.generation, 1);
    // Rigid motion: v + ω×r at the fragment's centre.
    EXPECT_TRUE(b.pose.velocity.isApprox(pose.velocity + pose.omega.cross(b.pose.centre - pose.centre), 1e-12));
    EXPECT_TRUE(b.pose.omega.isApprox(pose.omega));
  }
  EXPECT_NEAR(pop.total_mass(), parent.mass, 1e-12 * parent.mass);
  EXPECT_NEAR(report.fines_mass, pop.fines_mass(), 1e-15);

  Motion before;
  before.mass = parent.mass;
  before.momentum = parent.mass * pose.velocity;
  const Eigen::Vector3d w = pose.rotation.transpose() * pose.omega;
  before.kinetic_energy = 0.5 * parent.mass * pose.velocity.squaredNorm() +
                          0.5 * w.dot(parent.shape.inertia(parent.mass / parent.shape.volume()) * w);
  pop.replacement_done(6, {{id, before}}, motion_of(plan));
  EXPECT_LT(pop.largest_momentum_error(), 1e-12);
  EXPECT_LT(std::abs(pop.largest_energy_gain()), 1e-9);  // rigid motion: kinetic energy kept
  for (const NewBody &b : plan.create) EXPECT_EQ(pop.find(b.id)->birth_step, 6);
  EXPECT_FALSE(pop.replacement_pending());

  // Energy budget: what left with the fines is the parents' kinetic energy minus the fragments',
  // and the fines' first moment closes the parent's (so potential energy m·g·z is conserved too).
  const Motion fragments = motion_of(plan).at(id);
  EXPECT_NEAR(pop.fines_kinetic_energy(), before.kinetic_energy - fragments.kinetic_energy,
              1e-12 * before.kinetic_energy);
  Eigen::Vector3d moment = pop.fines_moment();
  for (const NewBody &b : plan.create) moment += b.mass * b.pose.centre;
  EXPECT_TRUE(moment.isApprox(parent.mass * pose.centre, 1e-9));
  // This breakage makes fines (the seed is fixed), so the fines carry kinetic energy away.
  ASSERT_GT(pop.fines_mass(), 1e-6 * parent.mass);
  EXPECT_GT(pop.fines_kinetic_energy(), 0.0);
  Population copy = population();
  copy.restore(pop.serialise());
  EXPECT_EQ(copy.fines_kinetic_energy(), pop.fines_kinetic_energy());
  EXPECT_TRUE(copy.fines_moment() == pop.fines_moment());
}

TEST(Population, ReplacementReportsMomentumAndEnergyThatTheSimulationChanged) {
  Population pop = population();
  const long long id = fed_body(pop);
  const double mass = pop.find(id)->mass;
  const auto contacts = contact(id, 2.0 * pop.find(id)->fracture_energy, mass);
  ASSERT_FALSE(pop.follow_cycles(contacts, 1, 0.0, true).breaking.empty());
  Pose pose;
  pose.velocity = {10.0, 0.0, 0.0};
  pop.break_body(id, pose, contacts.at(id), 1, 0.0);
  const ReplacementPlan plan = pop.plan_replacement({{id, pose}});
  std::map<long long, Motion> after = motion_of(plan);
  after[id].momentum *= 1.01;
  after[id].kinetic_energy *= 1.02;
  Motion before{mass, mass * pose.velocity, 0.5 * mass * 100.0};
  pop.replacement_done(2, {{id, before}}, after);
  EXPECT_GT(pop.largest_momentum_error(), 0.005);
  EXPECT_GT(pop.largest_energy_gain(), 0.01);
}

TEST(Population, BreakageOffKeepsBodiesWholeAndOnlyDamages) {
  Population pop = population();
  const long long id = fed_body(pop);
  const double mass = pop.find(id)->mass, strength = pop.find(id)->fracture_energy;
  EXPECT_TRUE(pop.follow_cycles(contact(id, 1.5 * strength, mass), 1, 0.0, false).breaking.empty());
  pop.follow_cycles({}, 2, 0.0, false);
  EXPECT_NE(pop.find(id), nullptr);
  EXPECT_EQ(pop.breakage_events(), 0);
  EXPECT_TRUE(pop.events().empty());  // a peak above the strength does not damage either
}

// A fragment born inside its parent's contact: with `discount` the energy it holds at birth does
// not count, with `count` it does.
TEST(Population, InheritedEnergyCountsOnlyWhenAskedTo) {
  for (const InheritedEnergy rule : {InheritedEnergy::discount, InheritedEnergy::count}) {
    Parameters p;
    p.min_size = 2e-3;
    p.inherited = rule;
    Population pop(p, FragmentOptions{}, 7);
    const long long id = fed_body(pop);
    const auto contacts = contact(id, 1.5 * pop.find(id)->fracture_energy, pop.find(id)->mass);
    pop.follow_cycles(contacts, 1, 0.0, true);
    pop.break_body(id, Pose{}, contacts.at(id), 1, 0.0);
    const ReplacementPlan plan = pop.plan_replacement({{id, Pose{}}});
    pop.replacement_done(2, {}, {});
    const long long fragment = plan.create.front().id;
    const Body &f = *pop.find(fragment);
    const double held = 1.2 * f.fracture_energy;  // at birth, above its strength
    const auto breaking = pop.follow_cycles(contact(fragment, held, f.mass), 2, 0.0, true).breaking;
    const bool broke = std::find(breaking.begin(), breaking.end(), fragment) != breaking.end();
    EXPECT_EQ(broke, rule == InheritedEnergy::count);
    if (rule == InheritedEnergy::discount) {  // loading on from there counts
      const auto later = pop.follow_cycles(contact(fragment, held + 1.01 * f.fracture_energy, f.mass), 3, 0.0, true).breaking;
      EXPECT_NE(std::find(later.begin(), later.end(), fragment), later.end());
    }
  }
}

TEST(Population, AdoptedSphereHasItsDiameterAsSize) {
  Population pop = population();
  const long long id = pop.adopt_sphere(0.005, 0.0014);
  EXPECT_DOUBLE_EQ(pop.find(id)->size, 0.01);
  EXPECT_DOUBLE_EQ(pop.find(id)->mass, 0.0014);
  EXPECT_DOUBLE_EQ(pop.feed_mass(), 0.0014);
  EXPECT_FALSE(pop.replacement_pending());
}

TEST(Population, RestartRecordRestoresTheWholeState) {
  Population pop = population();
  const long long id = fed_body(pop);
  const double mass = pop.find(id)->mass;
  const auto contacts = contact(id, 1.2 * pop.find(id)->fracture_energy, mass);
  pop.follow_cycles(contacts, 1, 0.0, true);
  pop.break_body(id, Pose{}, contacts.at(id), 1, 0.0);  // fragments pending
  const std::vector<double> state = pop.serialise();
  Population copy = population(5e-3);  // other parameters: the record holds the state only
  copy.restore(state);
  EXPECT_EQ(copy.serialise(), state);
  const Ledger a = pop.ledger({}, 1.0, {}), b = copy.ledger({}, 1.0, {});
  ASSERT_EQ(a.rows.size(), b.rows.size());
  for (size_t k = 0; k < a.rows.size(); ++k) {
    EXPECT_EQ(a.rows[k].id, b.rows[k].id);
    EXPECT_EQ(a.rows[k].mass, b.rows[k].mass);
    EXPECT_TRUE(a.rows[k].position == b.rows[k].position);
  }
  EXPECT_EQ(copy.parents_to_replace(), pop.parents_to_replace());

  std::vector<double> wrong = state;
  wrong[0] = 99.0;
  EXPECT_THROW(copy.restore(wrong), std::runtime_error);
  EXPECT_THROW(copy.restore(std::vector<double>(state.begin(), state.end() - 3)), std::runtime_error);
}

TEST(Population, LedgerAddsUpToTheFeedMass) {
  Population pop = population();
  const long long id = fed_body(pop);
  const auto contacts = contact(id, 3.0 * pop.find(id)->fracture_energy, pop.find(id)->mass);
  pop.follow_cycles(contacts, 1, 0.0, true);
  pop.break_body(id, Pose{}, contacts.at(id), 1, 0.0);
  const Ledger ledger = pop.ledger({}, 0.5, {{"rpm", "1000"}});
  double mass = 0.0;
  for (const LedgerRow &row : ledger.rows) mass += row.mass;
  EXPECT_NEAR(mass, ledger.header.feed_mass, 1e-12 * mass);
  EXPECT_EQ(ledger.header.find("rpm").value_or(""), "1000");
  EXPECT_EQ(ledger.header.seed, 7);
}

TEST(Population, RefusesBadParametersAndUnknownBodies) {
  Parameters p;
  p.sigma2 = -1.0;
  EXPECT_THROW(Population(p, FragmentOptions{}, 1), std::invalid_argument);
  FragmentOptions o;
  o.single_sphere_size = -1.0;
  EXPECT_THROW(Population(Parameters{}, o, 1), std::invalid_argument);
  Population pop = population();
  EXPECT_THROW(pop.break_body(42, Pose{}, BodyContact{}, 0, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace crush::tavares

namespace crush::tavares {
namespace {

Pose moving(const Eigen::Vector3d &centre, const Eigen::Vector3d &velocity,
            const Eigen::Vector3d &omega = Eigen::Vector3d::Zero()) {
  Pose p;
  p.centre = centre;
  p.velocity = velocity;
  p.omega = omega;
  return p;
}

TEST(PopulationRetirement, BelowTheLevelAndMovingDownOnly) {
  Population pop = population();
  const long long a = fed_body(pop), b = fed_body(pop), c = fed_body(pop);
  RetirementRules rules;
  rules.below_z = -0.1;
  const std::map<long long, Pose> poses = {{a, moving({0, 0, -0.2}, {1, 0, -0.5})},
                                           {b, moving({0, 0, -0.2}, {0, 0, 0.5})},   // rising
                                           {c, moving({0, 0, 0.0}, {0, 0, -3.0})}};  // above
  EXPECT_EQ(pop.choose_retirements(poses, rules), std::vector<long long>{a});
}

TEST(PopulationRetirement, RestNeedsTwoSlowChecksInARowCountingTheSpin) {
  Population pop = population();
  const long long a = fed_body(pop), b = fed_body(pop);
  RetirementRules rules;
  rules.rest_speed = 0.05;
  // b's centre is still but it spins: ω times its farthest vertex (0.0167 m) is 0.167 m/s.
  const std::map<long long, Pose> poses = {{a, moving({0, 0, 0}, {0.01, 0, 0})},
                                           {b, moving({0, 0, 0}, {0, 0, 0}, {0, 0, 10.0})}};
  EXPECT_TRUE(pop.choose_retirements(poses, rules).empty());  // first slow check
  EXPECT_EQ(pop.choose_retirements(poses, rules), std::vector<long long>{a});
  std::map<long long, Pose> fast = {{a, moving({0, 0, 0}, {1.0, 0, 0})}};
  Population other = population();
  const long long d = fed_body(other);
  other.choose_retirements({{d, moving({0, 0, 0}, {0.01, 0, 0})}}, rules);
  other.choose_retirements({{d, moving({0, 0, 0}, {1.0, 0, 0})}}, rules);  // moving again
  EXPECT_TRUE(other.choose_retirements({{d, moving({0, 0, 0}, {0.01, 0, 0})}}, rules).empty());
}

TEST(PopulationRetirement, RetiredBodiesStayInTheProductWhereTheyLeftAndTakeTheirEnergy) {
  Population pop = population();
  const long long a = fed_body(pop), b = fed_body(pop);
  const double mass = pop.find(a)->mass;
  Motion motion;
  motion.mass = mass;
  motion.kinetic_energy = 0.5 * mass * 4.0;
  pop.retire(a, Fate::retired, moving({0.1, 0.2, -0.3}, {0, 0, -2}), motion);
  pop.retire(b, Fate::lost, moving({0.9, 0, 0}, {3, 0, 0}), motion);
  EXPECT_THROW(pop.retire(a, Fate::lost, Pose{}, motion), std::invalid_argument);
  EXPECT_EQ(pop.count(Fate::retired), 1);
  EXPECT_EQ(pop.count(Fate::lost), 1);
  EXPECT_EQ(pop.count(Fate::simulated), 0);
  EXPECT_DOUBLE_EQ(pop.departed_kinetic_energy(), 2.0 * motion.kinetic_energy);
  EXPECT_NEAR(pop.departed_moment().z(), mass * -0.3, 1e-15);
  // A retired body is no longer loaded: its cycle is not followed.
  EXPECT_TRUE(pop.follow_cycles(contact(a, 1e6, mass), 5, 0.0, true).breaking.empty());
  EXPECT_TRUE(pop.choose_retirements({{a, moving({0, 0, -1}, {0, 0, -1})}}, {-0.1, 0.0}).empty());

  const Ledger ledger = pop.ledger({}, 0.01, {});
  ASSERT_EQ(ledger.rows.size(), 2u);
  EXPECT_EQ(ledger.rows[0].kind, LedgerKind::retired);
  EXPECT_EQ(ledger.rows[0].position, Eigen::Vector3d(0.1, 0.2, -0.3));
  EXPECT_EQ(ledger.rows[1].kind, LedgerKind::lost);
  EXPECT_EQ(ledger.header.find("retired"), "1");
  EXPECT_EQ(ledger.header.find("lost"), "1");

  Population restored;
  restored.restore(pop.serialise());
  EXPECT_EQ(restored.count(Fate::retired), 1);
  EXPECT_EQ(restored.find(b)->fate, Fate::lost);
  EXPECT_EQ(restored.find(b)->last_pose.velocity, Eigen::Vector3d(3, 0, 0));
  EXPECT_DOUBLE_EQ(restored.departed_kinetic_energy(), pop.departed_kinetic_energy());
}

}  // namespace
}  // namespace crush::tavares
