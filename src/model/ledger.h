// The files a run writes (docs/model.md §9): the fragment ledger (ledger.csv v3, v1 and v2 read
// too), the body polyhedra (shapes.csv v1) and the damage/breakage event log (events.csv v3, v1
// and v2 read too). This is the
// one reader and writer of these formats, shared by the breakage fix and crush-post. Writers replace
// the file atomically (temporary file, then rename); readers validate the version, the columns, every
// number and the mass balance, and throw std::runtime_error naming file:line.
#ifndef CRUSH_MODEL_LEDGER_H
#define CRUSH_MODEL_LEDGER_H

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace crush {

constexpr int kLedgerVersion = 3;        // written; v2 = v1 + min_size, v3 = v2 + status (both required)
constexpr int kOldestLedgerVersion = 1;  // read: v1 files have no min_size
constexpr int kShapesVersion = 1;
constexpr int kEventsVersion = 3;  // v1 (without the cycle's provenance) and v2 (without its onset) are read too
constexpr double kLedgerMassTolerance = 1e-9;  // allowed relative mismatch of sum(mass) and feed_mass

// Header line: "# crush-ledger v3 status=<running|complete> feed_mass=<kg> feed_size=<m> seed=<n>
// time=<s> min_size=<m> [key=value ...]".
struct LedgerHeader {
  // running in every write of a run but its last one, made when the run's input ended as planned
  // (docs/runs.md); "" when read from a v1 or v2 file (written before there was a status).
  std::string status = "running";
  double feed_mass = 0.0;  // kg
  double feed_size = 0.0;  // m
  long long seed = 0;
  double time = 0.0;  // s
  // Pieces at or below this size were not simulated but written as fines rows (m; docs/model.md
  // §3.7). Required by the writer; absent when read from a v1 file.
  std::optional<double> min_size;
  // Further key=value pairs in file order (rpm, shape, V, C, e_dissipated in J/kg, ...).
  std::vector<std::pair<std::string, std::string>> extra;

  std::optional<std::string> find(const std::string &key) const;
  // The value of an extra key as a number; nullopt when the key is absent, std::runtime_error when
  // the value is not a number.
  std::optional<double> number(const std::string &key) const;
  void set(const std::string &key, const std::string &value);  // adds or replaces an extra key
};

// body: simulated to the end; retired / lost: a body taken out of the simulation (it could no
// longer break, or it left the box), with its position and velocity then; fines: see below.
enum class LedgerKind { body, fines, retired, lost };

// One ledger row, SI units. For fines rows id is the parent's id, d_eq = d_sieve is the upper size of
// the fines bin, position and velocity are the parent's at breakage and the orientation is identity.
struct LedgerRow {
  LedgerKind kind = LedgerKind::body;
  long long id = 0;
  long long parent = 0;
  int generation = 0;
  double mass = 0.0;    // kg
  double volume = 0.0;  // m^3
  double d_eq = 0.0;    // volume-equivalent diameter, m
  double d_sieve = 0.0; // sieve size (smallest square aperture it passes), m
  double a = 0.0, b = 0.0, c = 0.0;  // principal dimensions, a >= b >= c, m
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};

struct Ledger {
  LedgerHeader header;
  std::vector<LedgerRow> rows;
};

// The column names of the CSV header row of ledger.csv v1, in order.
const std::vector<std::string> &ledger_columns();

// Writes ledger.csv (v2) atomically. Numbers are written in shortest round-trip form, so reading the
// file back gives the same doubles. Throws when the rows' masses do not add up to feed_mass or the
// header has no min_size.
void write_ledger(const std::string &path, const Ledger &ledger);

// Reads and validates ledger.csv (v1 or v2): version, the header's required keys, column row, 21 fields per row, kind, integers, finite
// numbers, mass > 0, sizes > 0, a >= b >= c, d_eq = d_sieve for fines, and the mass balance
// |sum(mass) - feed_mass| <= 1e-9 feed_mass. Errors name path:line.
Ledger read_ledger(const std::string &path);

// shapes.csv v1: "# crush-shapes v1", then "id,x,y,z", one row per vertex of a body's convex
// polyhedron in the body frame (m, relative to the body's centre of mass).
using BodyShapes = std::map<long long, std::vector<Eigen::Vector3d>>;
void write_shapes(const std::string &path, const BodyShapes &shapes);
BodyShapes read_shapes(const std::string &path);

// events.csv v1: "# crush-events v1", then the column row, one row per damage or breakage event.
enum class EventKind { damage, breakage };

// The step a loading cycle began (its e_c first reached e_min): the body's speed then (lab frame:
// against a wall at rest, like the anvils or the plate, the impact speed), the angle between its
// velocity and the normal of its contact of largest force (from the body toward the partner, in
// degrees: 0 head-on, 90 grazing), that contact's point, and whether the partner is a wall. time
// is NaN where unknown (logs older than v3).
struct CycleOnset {
  double time = std::numeric_limits<double>::quiet_NaN();  // s
  double speed = 0.0;      // m/s
  double angle_deg = 0.0;  // degrees
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  bool wall = false;

  static CycleOnset at(double time, const Eigen::Vector3d &velocity, const Eigen::Vector3d &point,
                       const Eigen::Vector3d &normal, bool wall);
  bool known() const { return !std::isnan(time); }
  // Horizontal distance of the contact point from the z axis (the rotor axis of the rotary decks), m.
  double radius() const { return std::hypot(point.x(), point.y()); }
};

struct BreakageEvent {
  double time = 0.0;  // s
  long long step = 0;
  EventKind kind = EventKind::damage;
  long long id = 0;
  int generation = 0;
  double size = 0.0;            // body size L, m
  double e_c = 0.0;             // peak specific contact energy of the cycle, J/kg
  double energy_before = 0.0;   // fracture energy E_{n-1}, J/kg
  double energy_after = 0.0;    // E_n (damage) or 0 (breakage), J/kg
  double damage = 0.0;          // D* of a damage event, 0 for breakage
  double t10 = 0.0;             // % of a breakage event, 0 for damage
  int fragments = 0;            // resolved fragments of a breakage event
  double fines_mass = 0.0;      // kg of unresolved fines of a breakage event
  // Where the cycle's energy came from (docs/model.md §3.2): the energy loaded into the body's
  // contacts since the cycle began (sum of the rises of e_c, J/kg), the largest rise in one step
  // (J/kg), the parent's stored energy the fragment inherited and that does not count (J/kg), and
  // the partners of its contacts at the event: walls and other bodies.
  double e_loaded = 0.0;
  double e_jump = 0.0;
  double e_inherited = 0.0;
  int wall_contacts = 0;
  int body_contacts = 0;
  // How the cycle began (docs/model.md §3.1): its number among the body's loading cycles (1 for
  // the first; 0 in logs older than v3) and its onset.
  int cycle = 0;
  CycleOnset onset{};
};

// An event whose e_c rose by more than `factor` times the body's fracture energy in one step
// (BreakageEvent::e_jump): a body checked every step breaks as soon as e_c crosses its strength,
// and an impact loads it over many steps, so such a jump is not impact loading (a contact created
// overlapping, docs/model.md §3.6). kJumpFactor is the default factor of the reports.
constexpr double kJumpFactor = 2.0;
inline bool jumped(const BreakageEvent &e, double factor = kJumpFactor) {
  return e.e_jump > factor * e.energy_before;
}

const std::vector<std::string> &event_columns();
void write_events(const std::string &path, const std::vector<BreakageEvent> &events);
std::vector<BreakageEvent> read_events(const std::string &path);

// Writes text to path through a temporary file in the same folder and a rename; throws naming path.
void write_text_atomically(const std::string &path, const std::string &text);

std::string to_string(LedgerKind kind);
std::string to_string(EventKind kind);

}  // namespace crush

#endif
