// fix breakage/tavares: its whole state as a restart record (see fix_breakage_tavares.h).
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "comm.h"
#include "update.h"

#include "liggghts/fix_breakage_tavares.h"

namespace LAMMPS_NS {

// Restart state: a flat list of doubles, written by rank 0, read by every rank. Integers are
// stored as doubles (exact below 2^53).
namespace {

constexpr double kStateVersion = 1.0;

struct StateWriter {
  std::vector<double> data;
  void put(double x) { data.push_back(x); }
  void put(const Eigen::Vector3d &v) { data.insert(data.end(), {v[0], v[1], v[2]}); }
  void put(const Eigen::Matrix3d &m) { data.insert(data.end(), m.data(), m.data() + 9); }
  void put(const crush::glue::BodyPose &p) {
    put(p.centre);
    put(p.rotation);
    put(p.velocity);
    put(p.omega);
  }
  void put(const std::vector<crush::Sphere> &spheres) {
    put(static_cast<double>(spheres.size()));
    for (const crush::Sphere &s : spheres) {
      put(s.centre);
      put(s.radius);
    }
  }
  void put(const crush::ConvexPolyhedron &p) {
    put(static_cast<double>(p.vertices().size()));
    for (const Eigen::Vector3d &v : p.vertices()) put(v);
    put(static_cast<double>(p.faces().size()));
    for (const crush::Face &f : p.faces()) {
      put(static_cast<double>(f.vertices.size()));
      for (int i : f.vertices) put(static_cast<double>(i));
      put(f.plane.normal);
      put(f.plane.offset);
      put(static_cast<double>(f.tag));
    }
  }
};

struct StateReader {
  const double *data;
  size_t size, at = 0;
  double get() {
    if (at >= size) throw std::runtime_error("restart state of fix breakage/tavares is truncated");
    return data[at++];
  }
  long long integer() { return std::llround(get()); }
  Eigen::Vector3d vector() {
    Eigen::Vector3d v;
    for (int k = 0; k < 3; ++k) v[k] = get();
    return v;
  }
  Eigen::Matrix3d matrix() {
    Eigen::Matrix3d m;
    for (int k = 0; k < 9; ++k) m.data()[k] = get();
    return m;
  }
  crush::glue::BodyPose pose() {
    crush::glue::BodyPose p;
    p.centre = vector();
    p.rotation = matrix();
    p.velocity = vector();
    p.omega = vector();
    return p;
  }
  std::vector<crush::Sphere> spheres() {
    std::vector<crush::Sphere> out(integer());
    for (crush::Sphere &s : out) {
      s.centre = vector();
      s.radius = get();
    }
    return out;
  }
  crush::ConvexPolyhedron polyhedron() {
    std::vector<Eigen::Vector3d> vertices(integer());
    for (Eigen::Vector3d &v : vertices) v = vector();
    std::vector<crush::Face> faces(integer());
    for (crush::Face &f : faces) {
      f.vertices.resize(integer());
      for (int &i : f.vertices) i = static_cast<int>(integer());
      f.plane.normal = vector();
      f.plane.offset = get();
      f.tag = static_cast<int>(integer());
    }
    return crush::ConvexPolyhedron::from_faces(std::move(vertices), std::move(faces));
  }
};

void put_row(StateWriter &w, const crush::LedgerRow &r) {
  w.put(r.kind == crush::LedgerKind::fines ? 1.0 : 0.0);
  for (double x : {static_cast<double>(r.id), static_cast<double>(r.parent),
                   static_cast<double>(r.generation), r.mass, r.volume, r.d_eq, r.d_sieve, r.a, r.b,
                   r.c})
    w.put(x);
  w.put(r.position);
  w.put(r.velocity);
  for (double x : {r.orientation.w(), r.orientation.x(), r.orientation.y(), r.orientation.z()}) w.put(x);
}

crush::LedgerRow get_row(StateReader &r) {
  crush::LedgerRow row;
  row.kind = r.get() != 0.0 ? crush::LedgerKind::fines : crush::LedgerKind::body;
  row.id = r.integer();
  row.parent = r.integer();
  row.generation = static_cast<int>(r.integer());
  for (double *x : {&row.mass, &row.volume, &row.d_eq, &row.d_sieve, &row.a, &row.b, &row.c}) *x = r.get();
  row.position = r.vector();
  row.velocity = r.vector();
  const double w = r.get(), x = r.get(), y = r.get(), z = r.get();
  row.orientation = Eigen::Quaterniond(w, x, y, z);
  return row;
}

void put_event(StateWriter &w, const crush::BreakageEvent &e) {
  for (double x : {e.time, static_cast<double>(e.step),
                   e.kind == crush::EventKind::breakage ? 1.0 : 0.0, static_cast<double>(e.id),
                   static_cast<double>(e.generation), e.size, e.e_c, e.energy_before,
                   e.energy_after, e.damage, e.t10, static_cast<double>(e.fragments), e.fines_mass})
    w.put(x);
}

crush::BreakageEvent get_event(StateReader &r) {
  crush::BreakageEvent e;
  e.time = r.get();
  e.step = r.integer();
  e.kind = r.get() != 0.0 ? crush::EventKind::breakage : crush::EventKind::damage;
  e.id = r.integer();
  e.generation = static_cast<int>(r.integer());
  for (double *x : {&e.size, &e.e_c, &e.energy_before, &e.energy_after, &e.damage, &e.t10}) *x = r.get();
  e.fragments = static_cast<int>(r.integer());
  e.fines_mass = r.get();
  return e;
}

}  // namespace

std::vector<double> FixBreakageTavares::pack_state() const {
  StateWriter w;
  for (double x : {kStateVersion, static_cast<double>(next_id_), feed_mass_, feed_size_,
                   static_cast<double>(breakage_events_), static_cast<double>(damage_events_),
                   max_bound_, static_cast<double>(min_type_), static_cast<double>(max_type_),
                   momentum_error_, energy_gain_, clock_, max_sphere_radius_})
    w.put(x);
  w.put(static_cast<double>(bodies_.size()));
  for (const auto &[id, b] : bodies_) {
    for (double x : {static_cast<double>(id), static_cast<double>(b.parent),
                     static_cast<double>(b.generation), b.fracture_energy, b.mass, b.size,
                     b.plain_sphere ? 1.0 : 0.0, b.cycle.loading() ? 1.0 : 0.0, b.cycle.peak(),
                     b.newborn ? 1.0 : 0.0, b.birth_step, b.cycle.inherited()})
      w.put(x);
    w.put(b.shape);
    w.put(b.clump);
  }
  w.put(static_cast<double>(fines_.size()));
  for (const crush::LedgerRow &row : fines_) put_row(w, row);
  w.put(static_cast<double>(events_.size()));
  for (const crush::BreakageEvent &e : events_) put_event(w, e);
  w.put(static_cast<double>(pending_.size()));
  for (const Pending &p : pending_) {
    w.put(static_cast<double>(p.id));
    w.put(static_cast<double>(p.parent));
    w.put(p.spec.spheres);
    for (double x : {p.spec.mass, p.spec.density}) w.put(x);
    w.put(p.spec.moments);
    w.put(p.spec.pose);
    w.put(static_cast<double>(p.spec.atom_type));
    w.put(static_cast<double>(p.spec.groupbit));
    w.put(p.in_space);
  }
  w.put(static_cast<double>(doomed_.size()));
  for (long long id : doomed_) w.put(static_cast<double>(id));
  w.put(static_cast<double>(pending_fines_.size()));
  for (const PendingFines &f : pending_fines_) {
    w.put(static_cast<double>(f.parent));
    w.put(f.offset);
    w.put(static_cast<double>(f.row));
  }
  w.put(static_cast<double>(parent_mass_.size()));
  for (const auto &[id, mass] : parent_mass_) {
    w.put(static_cast<double>(id));
    w.put(mass);
    w.put(parent_inertia_.at(id));
  }
  w.put(static_cast<double>(labels_.size()));  // checked on restart, not restored
  return w.data;
}

void FixBreakageTavares::unpack_state(const double *data, size_t size) {
  StateReader r{data, size};
  if (r.get() != kStateVersion)
    throw std::runtime_error("restart state of fix breakage/tavares has an unknown version");
  next_id_ = r.integer();
  feed_mass_ = r.get();
  feed_size_ = r.get();
  breakage_events_ = static_cast<int>(r.integer());
  damage_events_ = static_cast<int>(r.integer());
  max_bound_ = r.get();
  min_type_ = static_cast<int>(r.integer());
  max_type_ = static_cast<int>(r.integer());
  momentum_error_ = r.get();
  energy_gain_ = r.get();
  clock_ = r.get();
  max_sphere_radius_ = r.get();
  bodies_.clear();
  for (long long n = r.integer(); n > 0; --n) {
    const long long id = r.integer();
    BodyState b;
    b.parent = r.integer();
    b.generation = static_cast<int>(r.integer());
    b.fracture_energy = r.get();
    b.mass = r.get();
    b.size = r.get();
    b.plain_sphere = r.get() != 0.0;
    const bool loading = r.get() != 0.0;
    const double peak = r.get();
    b.newborn = r.get() != 0.0;
    b.birth_step = r.get();
    b.cycle.restore(loading, peak, r.get());
    b.shape = r.polyhedron();
    b.clump = r.spheres();
    bodies_.emplace(id, std::move(b));
  }
  fines_.clear();
  for (long long n = r.integer(); n > 0; --n) fines_.push_back(get_row(r));
  events_.clear();
  for (long long n = r.integer(); n > 0; --n) events_.push_back(get_event(r));
  pending_.clear();
  for (long long n = r.integer(); n > 0; --n) {
    Pending p;
    p.id = r.integer();
    p.parent = r.integer();
    p.spec.spheres = r.spheres();
    p.spec.mass = r.get();
    p.spec.density = r.get();
    p.spec.moments = r.vector();
    p.spec.pose = r.pose();
    p.spec.atom_type = static_cast<int>(r.integer());
    p.spec.groupbit = static_cast<int>(r.integer());
    p.in_space = r.pose();
    pending_.push_back(std::move(p));
  }
  doomed_.clear();
  for (long long n = r.integer(); n > 0; --n) doomed_.push_back(r.integer());
  pending_fines_.clear();
  for (long long n = r.integer(); n > 0; --n) {
    PendingFines f;
    f.parent = r.integer();
    f.offset = r.vector();
    f.row = static_cast<size_t>(r.integer());
    pending_fines_.push_back(f);
  }
  parent_mass_.clear();
  parent_inertia_.clear();
  for (long long n = r.integer(); n > 0; --n) {
    const long long id = r.integer();
    parent_mass_[id] = r.get();
    parent_inertia_[id] = r.matrix();
  }
  r.integer();
}

void FixBreakageTavares::write_restart(FILE *fp) {
  if (comm->me != 0) return;
  const std::vector<double> state = pack_state();
  const double count = static_cast<double>(state.size());
  const int bytes = static_cast<int>((state.size() + 1) * sizeof(double));
  fwrite(&bytes, sizeof(int), 1, fp);
  fwrite(&count, sizeof(double), 1, fp);
  fwrite(state.data(), sizeof(double), state.size(), fp);
}

void FixBreakageTavares::restart(char *buf) {
  const double *data = reinterpret_cast<const double *>(buf);
  try {
    unpack_state(data + 1, static_cast<size_t>(std::llround(data[0])));
  } catch (const std::exception &e) {
    fail(e.what());
  }
  if (!pending_.empty() || !doomed_.empty()) next_reneighbor = update->ntimestep + 1;
}

}  // namespace LAMMPS_NS
