#include "liggghts/fix_crush_rotor.h"

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "atom.h"
#include "comm.h"
#include "container.h"
#include "error.h"
#include "fix_mesh.h"
#include "input.h"
#include "modify.h"
#include "neighbor.h"
#include "tri_mesh.h"
#include "update.h"
#include "variable.h"

#include "model/arguments.h"

namespace LAMMPS_NS {

namespace {

using NodeVelocity = MultiVectorContainer<double, 3, 3>;

[[noreturn]] void bad_argument(Error *error, const std::string &message) {
  error->all(FLERR, ("fix crush/rotor: " + message).c_str());
  std::abort();
}

const char *const kUsage =
    "use fix ID group crush/rotor mesh MESHID origin X Y Z axis AX AY AZ omega W|v_NAME "
    "[every K | lag F] [pause yes|no] [margin M] [axisymmetric yes|no]";

}  // namespace

FixCrushRotor::FixCrushRotor(LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg) {
  try {
    read_arguments(std::vector<std::string>(arg + 3, arg + narg));
  } catch (const std::invalid_argument &e) {
    bad_argument(error, e.what());
  }
  attach_mesh();

  force_reneighbor = 1;
  next_reneighbor = -1;
  vector_flag = 1;
  size_vector = 7;
  global_freq = 1;
  extvector = 0;
  time_integrate = 0;
}

// The keywords, the required ones given, every and lag not both, the axis a unit vector.
void FixCrushRotor::read_arguments(const std::vector<std::string> &words) {
  using namespace crush::args;
  std::set<std::string> given;
  for (KeywordArgs a(words); !a.done();) {
    const std::string key = a.keyword();
    int nvalues = 1;
    if (key == "mesh") {
      mesh_id_ = a.value();
    } else if (key == "origin" || key == "axis") {
      nvalues = 3;
      a.need(nvalues);
      double *v = key == "origin" ? origin_ : axis_;
      for (int k = 0; k < 3; ++k) v[k] = real(key, a.value(k), Range::any(), key == "origin" ? "m" : "");
    } else if (key == "omega") {
      if (a.value().rfind("v_", 0) == 0) omega_variable_ = a.value().substr(2);
      else omega_ = real(key, a.value(), Range::any(), "rad/s");
    } else if (key == "every") {
      every_ = static_cast<int>(integer(key, a.value(), 1, 1000000000));
    } else if (key == "lag") {
      lag_fraction_ = real(key, a.value(), Range::between(0.0, 1.0));
    } else if (key == "pause") {
      pause_ = yes_no(key, a.value());
    } else if (key == "margin") {
      margin_ = real(key, a.value(), Range::at_least(0.0), "m");
    } else if (key == "axisymmetric") {
      axisymmetric_ = yes_no(key, a.value());
    } else {
      throw std::invalid_argument(unknown_keyword(
          key, {"mesh", "origin", "axis", "omega", "every", "lag", "pause", "margin", "axisymmetric"}));
    }
    given.insert(key);
    a.next(nvalues);
  }
  for (const char *required : {"mesh", "origin", "axis", "omega"})
    if (!given.count(required))
      throw std::invalid_argument(std::string("missing keyword ") + required + "; " + kUsage);
  if (given.count("every") && given.count("lag"))
    throw std::invalid_argument("every and lag exclude each other; give one of them");
  const double length = std::sqrt(axis_[0] * axis_[0] + axis_[1] * axis_[1] + axis_[2] * axis_[2]);
  if (!(length > 0.0)) throw std::invalid_argument("axis 0 0 0 is not allowed; give a direction");
  for (double &a : axis_) a /= length;
}

// The mesh to turn: a fix mesh/surface without a surface velocity of its own; the omega variable.
void FixCrushRotor::attach_mesh() {
  fix_mesh_ = find_mesh();
  if (!fix_mesh_)
    bad_argument(error, "mesh " + mesh_id_ + " is not the ID of a fix mesh/surface");
  if (fix_mesh_->surfaceVel())
    bad_argument(error, "mesh " + mesh_id_ +
                            " has a surface velocity (velocity or surface_ang_vel of fix mesh/surface); "
                            "give it none: this fix sets the wall velocity");
  if (!omega_variable_.empty()) current_omega();  // checks the variable now
}

FixCrushRotor::~FixCrushRotor() = default;

FixMesh *FixCrushRotor::find_mesh() const {
  const int i = modify->find_fix(mesh_id_.c_str());
  return i < 0 ? nullptr : dynamic_cast<FixMesh *>(modify->fix[i]);
}

// The nodes are readable on the triangle mesh only (AbstractMesh hides them).
TriMesh *FixCrushRotor::tri_mesh() const {
  auto *mesh = dynamic_cast<TriMesh *>(fix_mesh_->mesh());
  if (!mesh) bad_argument(error, "mesh " + mesh_id_ + " is not a triangle mesh");
  return mesh;
}

int FixCrushRotor::setmask() { return FixConst::INITIAL_INTEGRATE | FixConst::PRE_NEIGHBOR; }

void FixCrushRotor::post_create() {
  if (axisymmetric_) return;  // the nodes never move: LIGGGHTS need not treat the mesh as moving
  if (!fix_mesh_->mesh()->registerMove(false, true, true)) {
    fix_mesh_->mesh()->unregisterMove(false, true, true);
    bad_argument(error, "mesh " + mesh_id_ + " is moved by another fix already; this fix must be its only mover");
  }
  registered_ = true;
}

void FixCrushRotor::pre_delete(bool) {
  FixMesh *mesh = find_mesh();
  if (registered_ && mesh && mesh == fix_mesh_) {
    mesh->mesh()->unregisterMove(false, true, true);
    if (auto *v = mesh->mesh()->prop().getElementProperty<NodeVelocity>("v")) v->setAll(0.0);
  }
  registered_ = false;
}

void FixCrushRotor::init() {
  if (find_mesh() != fix_mesh_)
    bad_argument(error, "mesh " + mesh_id_ + " was unfixed or replaced; unfix this fix before its mesh");
  if (!omega_variable_.empty()) {
    omega_ivar_ = input->variable->find(const_cast<char *>(omega_variable_.c_str()));
    if (omega_ivar_ < 0) bad_argument(error, "omega v_" + omega_variable_ + ": no such variable");
    if (!input->variable->equalstyle(omega_ivar_))
      bad_argument(error, "omega v_" + omega_variable_ + " is not an equal-style variable");
  }
}

// Reach (largest distance of a node from the axis) and axial extent of the mesh.
void FixCrushRotor::measure_mesh() {
  TriMesh *mesh = tri_mesh();
  const int n = mesh->size(), nodes = mesh->numNodes();
  double extent[3] = {0.0, -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < nodes; ++j) {
      double p[3], r[3], along = 0.0, squared = 0.0;
      mesh->node(i, j, p);
      for (int k = 0; k < 3; ++k) {
        r[k] = p[k] - origin_[k];
        along += r[k] * axis_[k];
        squared += r[k] * r[k];
      }
      extent[0] = std::max(extent[0], std::sqrt(std::max(0.0, squared - along * along)));
      extent[1] = std::max(extent[1], along);
      extent[2] = std::max(extent[2], -along);
    }
  double global[3];
  MPI_Allreduce(extent, global, 3, MPI_DOUBLE, MPI_MAX, world);
  if (!(global[0] > 0.0))
    bad_argument(error, "mesh " + mesh_id_ + " has no node off the axis: nothing to turn");
  axial_hi_ = global[1];
  axial_lo_ = -global[2];
  schedule_ = std::make_unique<crush::RotorSchedule>(global[0]);
  measure_profile(mesh);
  if (every_ > 0) schedule_->jump_every(every_);
  else schedule_->allowed_lag(0.0);
}

// The (rho, z) boxes of every owned triangle of every rank, the same profile on all ranks
// (turning about the axis changes no box, so it is measured once).
void FixCrushRotor::measure_profile(TriMesh *mesh) {
  std::vector<double> local;
  for (int i = 0; i < mesh->sizeLocal(); ++i) {
    crush::SweptProfile::Point p[3];
    for (int j = 0; j < 3; ++j) {
      double node[3];
      mesh->node(i, j, node);
      for (int k = 0; k < 3; ++k) p[j][k] = node[k] - origin_[k];
    }
    const auto box = crush::SweptProfile::triangle_box(p[0], p[1], p[2], {axis_[0], axis_[1], axis_[2]});
    local.insert(local.end(), {box.rho_lo, box.rho_hi, box.z_lo, box.z_hi});
  }
  int count = static_cast<int>(local.size());
  std::vector<int> counts(comm->nprocs), offsets(comm->nprocs, 0);
  MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, world);
  for (int r = 1; r < comm->nprocs; ++r) offsets[r] = offsets[r - 1] + counts[r - 1];
  std::vector<double> all(static_cast<std::size_t>(offsets.back() + counts.back()));
  MPI_Allgatherv(local.data(), count, MPI_DOUBLE, all.data(), counts.data(), offsets.data(), MPI_DOUBLE, world);
  std::vector<crush::SweptProfile::Box> boxes;
  for (std::size_t b = 0; b + 3 < all.size(); b += 4) boxes.push_back({all[b], all[b + 1], all[b + 2], all[b + 3]});
  profile_ = std::make_unique<crush::SweptProfile>(boxes, schedule_->reach() / 400.0);
}

double FixCrushRotor::smallest_radius() const {
  double smallest = std::numeric_limits<double>::infinity(), global = 0.0;
  for (int i = 0; i < atom->nlocal; ++i)
    if (atom->mask[i] & groupbit) smallest = std::min(smallest, atom->radius[i]);
  MPI_Allreduce(&smallest, &global, 1, MPI_DOUBLE, MPI_MIN, world);
  return global;
}

// The lag rule: D = F·min(smallest radius, skin/2).
void FixCrushRotor::update_allowed_lag() {
  if (!schedule_->uses_lag_rule()) return;
  schedule_->set_allowed_lag(lag_fraction_ * std::min(smallest_radius(), 0.5 * neighbor->skin));
}

bool FixCrushRotor::body_can_reach() const {
  const double margin = margin_ >= 0.0 ? margin_ : neighbor->skin;
  const double reach = schedule_->reach();
  int near = 0;
  double **x = atom->x;
  for (int i = 0; i < atom->nlocal && !near; ++i) {
    if (!(atom->mask[i] & groupbit)) continue;
    const double gap = atom->radius[i] + margin;
    double along = 0.0, squared = 0.0;
    for (int k = 0; k < 3; ++k) {
      const double r = x[i][k] - origin_[k];
      along += r * axis_[k];
      squared += r * r;
    }
    if (along < axial_lo_ - gap || along > axial_hi_ + gap) continue;
    const double limit = reach + gap, rho2 = squared - along * along;
    if (rho2 < limit * limit && profile_->may_touch(std::sqrt(std::max(0.0, rho2)), along, gap)) near = 1;
  }
  int global = 0;
  MPI_Allreduce(&near, &global, 1, MPI_INT, MPI_MAX, world);
  return global != 0;
}

double FixCrushRotor::current_omega() {
  if (omega_variable_.empty()) return omega_;
  if (omega_ivar_ < 0) {
    omega_ivar_ = input->variable->find(const_cast<char *>(omega_variable_.c_str()));
    if (omega_ivar_ < 0) bad_argument(error, "omega v_" + omega_variable_ + ": no such variable");
    if (!input->variable->equalstyle(omega_ivar_))
      bad_argument(error, "omega v_" + omega_variable_ + " is not an equal-style variable");
  }
  modify->clearstep_compute();
  omega_ = input->variable->compute_equal(omega_ivar_);
  modify->addstep_compute(update->ntimestep + 1);
  return omega_;
}

// The mesh's per-node velocity "v", made if missing; looked up by name once per run, not per step.
void FixCrushRotor::find_wall_velocity() {
  TriMesh *mesh = tri_mesh();
  auto *v = mesh->prop().getElementProperty<NodeVelocity>("v");
  if (!v) {
    mesh->prop().addElementProperty<NodeVelocity>("v", "comm_exchange_borders", "frame_invariant", "restart_no");
    v = mesh->prop().getElementProperty<NodeVelocity>("v");
  }
  triangles_ = mesh;
  node_velocity_ = v;
}

// Wall velocity of every node (owned and ghost elements): omega x (node - origin).
void FixCrushRotor::set_wall_velocity(double omega) {
  TriMesh *mesh = triangles_;
  NodeVelocity *v = node_velocity_;
  double ***velocity = v->begin();
  const int n = std::min(mesh->size(), v->size()), nodes = mesh->numNodes();
  const double w[3] = {omega * axis_[0], omega * axis_[1], omega * axis_[2]};
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < nodes; ++j) {
      double p[3];
      mesh->node(i, j, p);
      const double r[3] = {p[0] - origin_[0], p[1] - origin_[1], p[2] - origin_[2]};
      velocity[i][j][0] = w[1] * r[2] - w[2] * r[1];
      velocity[i][j][1] = w[2] * r[0] - w[0] * r[2];
      velocity[i][j][2] = w[0] * r[1] - w[1] * r[0];
    }
  velocity_omega_ = omega;
  velocity_valid_ = true;
}

void FixCrushRotor::setup(int) {
  const bool first = !schedule_;
  if (first) measure_mesh();
  update_allowed_lag();
  angle_at_build_ = schedule_->mesh_angle();
  find_wall_velocity();
  set_wall_velocity(current_omega());
  if (first && comm->me == 0) {
    const double step = std::abs(omega_) * schedule_->reach() * update->dt;
    std::string rule;
    if (every_ > 0) {
      rule = "a jump every " + std::to_string(every_) + " steps";
    } else {
      char text[200];
      const double allowed = schedule_->allowed();
      std::snprintf(text, sizeof text, "lag %g of min(smallest radius, skin/2) = %g m: a jump every ~%.0f steps",
                    lag_fraction_, allowed, step > 0.0 ? std::max(1.0, std::floor(2.0 * allowed / step)) : 0.0);
      rule = text;
    }
    char line[512];
    std::snprintf(line, sizeof line,
                  "fix crush/rotor: mesh %s, reach %g m, axial extent %g..%g m, omega %g rad/s, rim step %g m; %s; pause %s\n",
                  mesh_id_.c_str(), schedule_->reach(), axial_lo_, axial_hi_, omega_, step, rule.c_str(),
                  pause_ ? "yes" : "no");
    if (screen) std::fputs(line, screen);
    if (logfile) std::fputs(line, logfile);
  }
}

void FixCrushRotor::initial_integrate(int) {
  const double omega = current_omega();
  const bool held = pause_ && !body_can_reach();
  const double turn = schedule_->advance(omega, update->dt, held);
  if (held) held_steps_ += 1.0;
  if (turn != 0.0 && !axisymmetric_) {
    fix_mesh_->mesh()->rotate(turn, axis_, origin_);
    jumps_ += 1.0;
    velocity_valid_ = false;
    if (schedule_->reach() * std::abs(schedule_->mesh_angle() - angle_at_build_) > 0.5 * neighbor->skin) {
      next_reneighbor = update->ntimestep;
      forced_builds_ += 1.0;
    }
  }
  if (!held) largest_lag_ = std::max(largest_lag_, axisymmetric_ ? 0.0 : schedule_->lag());
  if (!velocity_valid_ || omega != velocity_omega_) set_wall_velocity(omega);
}

void FixCrushRotor::pre_neighbor() {
  angle_at_build_ = schedule_ ? schedule_->mesh_angle() : 0.0;
  if (schedule_) update_allowed_lag();
}

double FixCrushRotor::compute_vector(int n) {
  if (!schedule_) return 0.0;
  switch (n) {
    case 0: return schedule_->true_angle();
    case 1: return axisymmetric_ ? 0.0 : schedule_->mesh_angle();
    case 2: return axisymmetric_ ? 0.0 : schedule_->lag();
    case 3: return largest_lag_;
    case 4: return jumps_;
    case 5: return held_steps_;
    case 6: return forced_builds_;
    default: return 0.0;
  }
}

}  // namespace LAMMPS_NS
