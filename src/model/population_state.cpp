// Population::serialise / restore: the whole breakage state as a flat list of doubles (integers
// stored exactly below 2^53), for restart files.
#include <cmath>
#include <stdexcept>

#include "model/population.h"

namespace crush::tavares {

namespace {

constexpr double kStateVersion = 6.0;  // 6: the loading cycles' count and onsets

struct Writer {
  std::vector<double> data;
  void put(double x) { data.push_back(x); }
  void put(const Eigen::Vector3d &v) { data.insert(data.end(), {v[0], v[1], v[2]}); }
  void put(const Eigen::Matrix3d &m) { data.insert(data.end(), m.data(), m.data() + 9); }
  void put(const Pose &p) {
    put(p.centre);
    put(p.rotation);
    put(p.velocity);
    put(p.omega);
  }
  void put(const std::vector<Sphere> &spheres) {
    put(static_cast<double>(spheres.size()));
    for (const Sphere &s : spheres) {
      put(s.centre);
      put(s.radius);
    }
  }
  void put(const ConvexPolyhedron &p) {
    put(static_cast<double>(p.vertices().size()));
    for (const Eigen::Vector3d &v : p.vertices()) put(v);
    put(static_cast<double>(p.faces().size()));
    for (const Face &f : p.faces()) {
      put(static_cast<double>(f.vertices.size()));
      for (int i : f.vertices) put(static_cast<double>(i));
      put(f.plane.normal);
      put(f.plane.offset);
      put(static_cast<double>(f.tag));
    }
  }
  void put(const LedgerRow &r) {
    put(r.kind == LedgerKind::fines ? 1.0 : 0.0);  // fines_ holds fines rows only
    for (double x : {static_cast<double>(r.id), static_cast<double>(r.parent),
                     static_cast<double>(r.generation), r.mass, r.volume, r.d_eq, r.d_sieve, r.a,
                     r.b, r.c})
      put(x);
    put(r.position);
    put(r.velocity);
    for (double x : {r.orientation.w(), r.orientation.x(), r.orientation.y(), r.orientation.z()})
      put(x);
  }
  void put(const CycleOnset &o) {  // a flag, not NaN, for an unknown onset: records compare equal
    for (double x : {o.known() ? 1.0 : 0.0, o.known() ? o.time : 0.0, o.speed, o.angle_deg}) put(x);
    put(o.point);
    put(o.wall ? 1.0 : 0.0);
  }
  void put(const BreakageEvent &e) {
    for (double x : {e.time, static_cast<double>(e.step),
                     e.kind == EventKind::breakage ? 1.0 : 0.0, static_cast<double>(e.id),
                     static_cast<double>(e.generation), e.size, e.e_c, e.energy_before,
                     e.energy_after, e.damage, e.t10, static_cast<double>(e.fragments),
                     e.fines_mass, e.e_loaded, e.e_jump, e.e_inherited,
                     static_cast<double>(e.wall_contacts), static_cast<double>(e.body_contacts),
                     static_cast<double>(e.cycle)})
      put(x);
    put(e.onset);
  }
};

struct Reader {
  const std::vector<double> &data;
  size_t at = 0;
  double get() {
    if (at >= data.size()) throw std::runtime_error("breakage state record is truncated");
    return data[at++];
  }
  long long integer() { return std::llround(get()); }
  size_t count() {
    const long long n = integer();
    if (n < 0 || static_cast<size_t>(n) > data.size())
      throw std::runtime_error("breakage state record is corrupt");
    return static_cast<size_t>(n);
  }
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
  Pose pose() {
    Pose p;
    p.centre = vector();
    p.rotation = matrix();
    p.velocity = vector();
    p.omega = vector();
    return p;
  }
  std::vector<Sphere> spheres() {
    std::vector<Sphere> out(count());
    for (Sphere &s : out) {
      s.centre = vector();
      s.radius = get();
    }
    return out;
  }
  ConvexPolyhedron polyhedron() {
    std::vector<Eigen::Vector3d> vertices(count());
    for (Eigen::Vector3d &v : vertices) v = vector();
    std::vector<Face> faces(count());
    for (Face &f : faces) {
      f.vertices.resize(count());
      for (int &i : f.vertices) i = static_cast<int>(integer());
      f.plane.normal = vector();
      f.plane.offset = get();
      f.tag = static_cast<int>(integer());
    }
    return ConvexPolyhedron::from_faces(std::move(vertices), std::move(faces));
  }
  LedgerRow row() {
    LedgerRow row;
    row.kind = get() != 0.0 ? LedgerKind::fines : LedgerKind::body;
    row.id = integer();
    row.parent = integer();
    row.generation = static_cast<int>(integer());
    for (double *x : {&row.mass, &row.volume, &row.d_eq, &row.d_sieve, &row.a, &row.b, &row.c})
      *x = get();
    row.position = vector();
    row.velocity = vector();
    const double w = get(), x = get(), y = get(), z = get();
    row.orientation = Eigen::Quaterniond(w, x, y, z);
    return row;
  }
  CycleOnset onset() {
    CycleOnset o;
    const bool known = get() != 0.0;
    const double time = get();
    if (known) o.time = time;
    o.speed = get();
    o.angle_deg = get();
    o.point = vector();
    o.wall = get() != 0.0;
    return o;
  }
  BreakageEvent event() {
    BreakageEvent e;
    e.time = get();
    e.step = integer();
    e.kind = get() != 0.0 ? EventKind::breakage : EventKind::damage;
    e.id = integer();
    e.generation = static_cast<int>(integer());
    for (double *x : {&e.size, &e.e_c, &e.energy_before, &e.energy_after, &e.damage, &e.t10})
      *x = get();
    e.fragments = static_cast<int>(integer());
    e.fines_mass = get();
    for (double *x : {&e.e_loaded, &e.e_jump, &e.e_inherited}) *x = get();
    e.wall_contacts = static_cast<int>(integer());
    e.body_contacts = static_cast<int>(integer());
    e.cycle = static_cast<int>(integer());
    e.onset = onset();
    return e;
  }
};

}  // namespace

std::vector<double> Population::serialise() const {
  Writer w;
  for (double x : {kStateVersion, static_cast<double>(next_id_), feed_mass_, feed_size_,
                   static_cast<double>(breakage_events_), static_cast<double>(damage_events_),
                   max_bound_, max_sphere_radius_, momentum_error_, energy_gain_,
                   fines_kinetic_energy_, departed_kinetic_energy_})
    w.put(x);
  w.put(fines_moment_);
  w.put(departed_moment_);
  w.put(static_cast<double>(bodies_.size()));
  for (const auto &[id, b] : bodies_) {
    for (double x : {static_cast<double>(id), static_cast<double>(b.parent),
                     static_cast<double>(b.generation), b.fracture_energy,
                     b.initial_fracture_energy, b.mass, b.size,
                     b.cycle.loading() ? 1.0 : 0.0, b.cycle.peak(), b.cycle.inherited(),
                     b.cycle.energy(), b.cycle.loaded(), b.cycle.largest_rise(),
                     b.newborn ? 1.0 : 0.0, static_cast<double>(b.birth_step),
                     static_cast<double>(b.fate), b.slow ? 1.0 : 0.0, static_cast<double>(b.cycles)})
      w.put(x);
    w.put(b.onset);
    w.put(b.last_pose);
    w.put(b.shape);
    w.put(b.clump);
  }
  w.put(static_cast<double>(fines_.size()));
  for (const LedgerRow &row : fines_) w.put(row);
  w.put(static_cast<double>(events_.size()));
  for (const BreakageEvent &e : events_) w.put(e);
  w.put(static_cast<double>(pending_.size()));
  for (const NewBody &b : pending_) {
    w.put(static_cast<double>(b.id));
    w.put(static_cast<double>(b.parent));
    w.put(b.spheres);
    w.put(static_cast<double>(b.held_spheres));
    w.put(b.mass);
    w.put(b.density);
    w.put(b.moments);
    w.put(b.pose);
    w.put(b.in_space);
    w.put(static_cast<double>(b.atom_type));
  }
  w.put(static_cast<double>(doomed_.size()));
  for (long long id : doomed_) w.put(static_cast<double>(id));
  w.put(static_cast<double>(pending_fines_.size()));
  for (const PendingFines &f : pending_fines_) {
    w.put(static_cast<double>(f.parent));
    w.put(f.offset);
    w.put(static_cast<double>(f.row));
  }
  return w.data;
}

void Population::restore(const std::vector<double> &state) {
  Reader r{state};
  if (r.get() != kStateVersion)
    throw std::runtime_error("breakage state record has an unknown version");
  next_id_ = r.integer();
  feed_mass_ = r.get();
  feed_size_ = r.get();
  breakage_events_ = static_cast<int>(r.integer());
  damage_events_ = static_cast<int>(r.integer());
  max_bound_ = r.get();
  max_sphere_radius_ = r.get();
  momentum_error_ = r.get();
  energy_gain_ = r.get();
  fines_kinetic_energy_ = r.get();
  departed_kinetic_energy_ = r.get();
  fines_moment_ = r.vector();
  departed_moment_ = r.vector();
  bodies_.clear();
  sieve_cache_.clear();
  for (size_t n = r.count(); n > 0; --n) {
    const long long id = r.integer();
    Body b;
    b.parent = r.integer();
    b.generation = static_cast<int>(r.integer());
    b.fracture_energy = r.get();
    b.initial_fracture_energy = r.get();
    b.mass = r.get();
    b.size = r.get();
    const bool loading = r.get() != 0.0;
    const double peak = r.get(), inherited = r.get(), energy = r.get(), loaded = r.get();
    b.cycle.restore(loading, peak, inherited, energy, loaded, r.get());
    b.newborn = r.get() != 0.0;
    b.birth_step = r.integer();
    const long long fate = r.integer();
    if (fate < 0 || fate > static_cast<long long>(Fate::lost))
      throw std::runtime_error("breakage state record is corrupt");
    b.fate = static_cast<Fate>(fate);
    b.slow = r.get() != 0.0;
    b.cycles = static_cast<int>(r.integer());
    b.onset = r.onset();
    b.last_pose = r.pose();
    b.shape = r.polyhedron();
    b.clump = r.spheres();
    bodies_.emplace(id, std::move(b));
  }
  fines_.clear();
  for (size_t n = r.count(); n > 0; --n) fines_.push_back(r.row());
  events_.clear();
  for (size_t n = r.count(); n > 0; --n) events_.push_back(r.event());
  pending_.clear();
  for (size_t n = r.count(); n > 0; --n) {
    NewBody b;
    b.id = r.integer();
    b.parent = r.integer();
    b.spheres = r.spheres();
    b.held_spheres = static_cast<int>(r.integer());
    b.mass = r.get();
    b.density = r.get();
    b.moments = r.vector();
    b.pose = r.pose();
    b.in_space = r.pose();
    b.atom_type = static_cast<int>(r.integer());
    pending_.push_back(std::move(b));
  }
  doomed_.clear();
  for (size_t n = r.count(); n > 0; --n) doomed_.push_back(r.integer());
  pending_fines_.clear();
  for (size_t n = r.count(); n > 0; --n) {
    PendingFines f;
    f.parent = r.integer();
    f.offset = r.vector();
    f.row = static_cast<size_t>(r.integer());
    pending_fines_.push_back(f);
  }
  if (r.at != state.size()) throw std::runtime_error("breakage state record has trailing data");
  fines_motion_.clear();
  replaced_poses_.clear();
}

}  // namespace crush::tavares
