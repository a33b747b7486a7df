#include "model/ledger.h"
#include "model/arguments.h"
#include "model/csv.h"
#include "model/text.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace crush {
namespace {

// Where a value came from, for error messages: "path:line".
struct Place {
  const std::string &path;
  int line;
  std::string str() const { return path + ":" + std::to_string(line); }
};

[[noreturn]] void fail(const Place &at, const std::string &what) {
  throw std::runtime_error(at.str() + ": " + what);
}

std::string strip_cr(std::string line) {
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return line;
}

double parse_double(const std::string &text, const Place &at, const std::string &name) {
  const std::optional<double> value = args::parse_real(text);
  if (!value) fail(at, name + " = '" + text + "' is not a finite number");
  return *value;
}

long long parse_integer(const std::string &text, const Place &at, const std::string &name) {
  const std::optional<long long> value = args::parse_integer(text);
  if (!value) fail(at, name + " = '" + text + "' is not an integer");
  return *value;
}

std::string format_double(double value) {
  char buffer[64];
  const auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  if (ec != std::errc()) throw std::runtime_error("cannot format number");
  return std::string(buffer, ptr);
}

std::string join(const std::vector<std::string> &fields) {
  std::string line;
  for (size_t i = 0; i < fields.size(); ++i) {
    if (i) line += ',';
    line += fields[i];
  }
  return line;
}

// Reads the version line "# crush-<format> v<N> ..." with oldest <= N <= version; returns N and
// the words after the version.
std::pair<int, std::vector<std::string>> read_version_line(std::istream &in, const std::string &path,
                                                           const std::string &format, int version,
                                                           int oldest) {
  std::string line;
  const Place at{path, 1};
  if (!std::getline(in, line)) fail(at, "empty file, expected '# crush-" + format + " v" +
                                            std::to_string(version) + " ...'");
  std::istringstream words(strip_cr(line));
  std::string hash, name, tag;
  words >> hash >> name >> tag;
  if (hash != "#" || name != "crush-" + format)
    fail(at, "first line must start with '# crush-" + format + " v" + std::to_string(version) +
                 "', found '" + strip_cr(line) + "'");
  int found = 0;
  for (int v = oldest; v <= version; ++v)
    if (tag == "v" + std::to_string(v)) found = v;
  if (found == 0) {
    std::string readable = "v" + std::to_string(oldest);
    for (int v = oldest + 1; v <= version; ++v) readable += (v == version ? " and v" : ", v") + std::to_string(v);
    fail(at, "unknown " + format + " format version '" + tag + "' (this build reads " + readable + ")");
  }
  std::vector<std::string> rest;
  for (std::string w; words >> w;) rest.push_back(w);
  return {found, rest};
}

std::vector<std::string> read_version_line(std::istream &in, const std::string &path,
                                           const std::string &format, int version) {
  return read_version_line(in, path, format, version, version).second;
}

void expect_columns(std::istream &in, const Place &at, const std::vector<std::string> &columns) {
  std::string line;
  if (!std::getline(in, line)) fail(at, "missing the column row '" + join(columns) + "'");
  if (csv::split(strip_cr(line)) != columns)
    fail(at, "column row must be '" + join(columns) + "', found '" + strip_cr(line) + "'");
}

std::ifstream open_for_reading(const std::string &path, const std::string &what) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + what + " " + path);
  return in;
}

void check_header_token(const std::string &text, const std::string &what) {
  if (text.empty() || text.find_first_of(" \t\r\n=,") != std::string::npos)
    throw std::runtime_error("ledger header " + what + " '" + text +
                             "' must be non-empty without spaces, '=' or ','");
}

// Reads the data rows after the column row: calls row(place, fields) for every non-empty line,
// after checking that it has one field per column.
template <typename Row>
void for_each_row(std::ifstream &in, const std::string &path,
                  const std::vector<std::string> &columns, Row row) {
  std::string line;
  int line_number = 2;
  while (std::getline(in, line)) {
    ++line_number;
    line = strip_cr(line);
    if (line.empty()) continue;
    const Place at{path, line_number};
    const std::vector<std::string> f = csv::split(line);
    if (f.size() != columns.size())
      fail(at, "row has " + std::to_string(f.size()) + " fields, expected " +
                   std::to_string(columns.size()) + " (" + join(columns) + ")");
    row(at, f);
  }
}

}  // namespace

std::optional<std::string> LedgerHeader::find(const std::string &key) const {
  for (const auto &[k, v] : extra)
    if (k == key) return v;
  return std::nullopt;
}

std::optional<double> LedgerHeader::number(const std::string &key) const {
  const auto text = find(key);
  if (!text) return std::nullopt;
  const std::optional<double> value = args::parse_real(*text);
  if (!value) throw std::runtime_error("ledger header key " + key + " = '" + *text + "' is not a number");
  return value;
}

void LedgerHeader::set(const std::string &key, const std::string &value) {
  for (auto &[k, v] : extra)
    if (k == key) {
      v = value;
      return;
    }
  extra.emplace_back(key, value);
}

std::string to_string(LedgerKind kind) {
  switch (kind) {
    case LedgerKind::body: return "body";
    case LedgerKind::fines: return "fines";
    case LedgerKind::retired: return "retired";
    case LedgerKind::lost: return "lost";
  }
  return "body";
}
std::string to_string(EventKind kind) { return kind == EventKind::damage ? "damage" : "breakage"; }

void write_text_atomically(const std::string &path, const std::string &text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw std::runtime_error("cannot write " + tmp);
    out << text;
    if (!out.flush()) {
      std::remove(tmp.c_str());
      throw std::runtime_error("cannot write " + tmp);
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot rename " + tmp + " to " + path);
  }
}

const std::vector<std::string> &ledger_columns() {
  static const std::vector<std::string> columns = {
      "kind", "id", "parent", "generation", "mass", "volume", "d_eq", "d_sieve", "a", "b", "c",
      "x",    "y",  "z",      "vx",         "vy",   "vz",     "qw",   "qx",      "qy", "qz"};
  return columns;
}

void write_ledger(const std::string &path, const Ledger &ledger) {
  const LedgerHeader &h = ledger.header;
  static const std::set<std::string> reserved = {"status", "feed_mass", "feed_size", "seed", "time", "min_size"};
  if (!h.min_size || !std::isfinite(*h.min_size) || !(*h.min_size > 0.0))
    throw std::runtime_error("ledger " + path + ": the header needs min_size > 0 (m); nothing written");
  if (h.status != "running" && h.status != "complete")
    throw std::runtime_error("ledger " + path + ": status '" + h.status + "', allowed: running, complete");
  std::string text = "# crush-ledger v" + std::to_string(kLedgerVersion) + " status=" + h.status +
                     " feed_mass=" + format_double(h.feed_mass) +
                     " feed_size=" + format_double(h.feed_size) + " seed=" + std::to_string(h.seed) +
                     " time=" + format_double(h.time) + " min_size=" + format_double(*h.min_size);
  for (const auto &[key, value] : h.extra) {
    check_header_token(key, "key");
    check_header_token(value, "value of " + key);
    if (reserved.count(key)) throw std::runtime_error("ledger header key " + key + " given twice");
    text += " " + key + "=" + value;
  }
  text += "\n" + join(ledger_columns()) + "\n";
  double total = 0.0;
  for (const LedgerRow &r : ledger.rows) {
    total += r.mass;
    const Eigen::Quaterniond &q = r.orientation;
    text += join({to_string(r.kind), std::to_string(r.id), std::to_string(r.parent),
                  std::to_string(r.generation), format_double(r.mass), format_double(r.volume),
                  format_double(r.d_eq), format_double(r.d_sieve), format_double(r.a),
                  format_double(r.b), format_double(r.c), format_double(r.position.x()),
                  format_double(r.position.y()), format_double(r.position.z()),
                  format_double(r.velocity.x()), format_double(r.velocity.y()),
                  format_double(r.velocity.z()), format_double(q.w()), format_double(q.x()),
                  format_double(q.y()), format_double(q.z())}) +
            "\n";
  }
  if (!(std::abs(total - h.feed_mass) <= kLedgerMassTolerance * h.feed_mass))
    throw std::runtime_error("ledger " + path + ": rows' masses add up to " + format_double(total) +
                             " kg but feed_mass = " + format_double(h.feed_mass) +
                             " kg (allowed relative difference 1e-9); nothing written");
  write_text_atomically(path, text);
}

Ledger read_ledger(const std::string &path) {
  std::ifstream in = open_for_reading(path, "ledger");
  Ledger ledger;
  LedgerHeader &h = ledger.header;
  const Place first{path, 1};
  std::set<std::string> seen;
  const auto [version, pairs] = read_version_line(in, path, "ledger", kLedgerVersion, kOldestLedgerVersion);
  h.status.clear();
  for (const std::string &pair : pairs) {
    const auto eq = pair.find('=');
    if (eq == std::string::npos || eq == 0)
      fail(first, "header entry '" + pair + "' is not key=value");
    const std::string key = pair.substr(0, eq), value = pair.substr(eq + 1);
    if (!seen.insert(key).second) fail(first, "header key " + key + " given twice");
    if (key == "feed_mass") h.feed_mass = parse_double(value, first, "feed_mass");
    else if (key == "feed_size") h.feed_size = parse_double(value, first, "feed_size");
    else if (key == "seed") h.seed = parse_integer(value, first, "seed");
    else if (key == "time") h.time = parse_double(value, first, "time");
    else if (key == "min_size") h.min_size = parse_double(value, first, "min_size");
    else if (key == "status" && version >= 3) h.status = value;
    else h.extra.emplace_back(key, value);
  }
  for (const char *key : {"feed_mass", "feed_size", "seed", "time"})
    if (!seen.count(key)) fail(first, std::string("header lacks the required key ") + key);
  if (version >= 2 && !seen.count("min_size")) fail(first, "header lacks the required key min_size (ledger v2)");
  if (version >= 3 && h.status != "running" && h.status != "complete")
    fail(first, seen.count("status") ? "status = '" + h.status + "', allowed: running, complete"
                                     : std::string("header lacks the required key status (ledger v3)"));
  if (h.min_size && !(*h.min_size > 0.0)) fail(first, "min_size = " + format_double(*h.min_size) + " m must be > 0");
  if (!(h.feed_mass > 0.0)) fail(first, "feed_mass must be > 0 kg");
  if (!(h.feed_size > 0.0)) fail(first, "feed_size must be > 0 m");
  if (const auto e = h.find("e_dissipated")) parse_double(*e, first, "e_dissipated");

  expect_columns(in, Place{path, 2}, ledger_columns());
  const std::vector<std::string> &columns = ledger_columns();
  double total = 0.0;
  for_each_row(in, path, columns, [&](const Place &at, const std::vector<std::string> &f) {
    LedgerRow r;
    if (f[0] == "body") r.kind = LedgerKind::body;
    else if (f[0] == "fines") r.kind = LedgerKind::fines;
    else if (f[0] == "retired") r.kind = LedgerKind::retired;
    else if (f[0] == "lost") r.kind = LedgerKind::lost;
    else fail(at, "kind = '" + f[0] + "', allowed: body, fines, retired, lost");
    r.id = parse_integer(f[1], at, "id");
    r.parent = parse_integer(f[2], at, "parent");
    const long long generation = parse_integer(f[3], at, "generation");
    if (generation < 0 || generation > 1000000) fail(at, "generation = " + f[3] + " must be >= 0");
    r.generation = static_cast<int>(generation);
    double v[17];
    for (int i = 0; i < 17; ++i) v[i] = parse_double(f[4 + i], at, columns[4 + i]);
    r.mass = v[0];
    r.volume = v[1];
    r.d_eq = v[2];
    r.d_sieve = v[3];
    r.a = v[4];
    r.b = v[5];
    r.c = v[6];
    r.position = {v[7], v[8], v[9]};
    r.velocity = {v[10], v[11], v[12]};
    if (!(r.mass > 0.0)) fail(at, "mass = " + f[4] + " must be > 0");
    if (r.volume < 0.0) fail(at, "volume = " + f[5] + " must be >= 0");
    if (!(r.d_eq > 0.0)) fail(at, "d_eq = " + f[6] + " must be > 0");
    if (!(r.d_sieve > 0.0)) fail(at, "d_sieve = " + f[7] + " must be > 0");
    if (r.kind == LedgerKind::fines && r.d_eq != r.d_sieve)
      fail(at, "fines row needs d_eq = d_sieve (the upper size of its bin), found " + f[6] +
                   " and " + f[7]);
    if (r.c < 0.0 || r.b < r.c || r.a < r.b)
      fail(at, "principal dimensions need a >= b >= c >= 0, found " + f[8] + ", " + f[9] + ", " +
                   f[10]);
    const Eigen::Quaterniond q(v[13], v[14], v[15], v[16]);
    if (std::abs(q.norm() - 1.0) > 1e-6)
      fail(at, "orientation quaternion (" + f[17] + "," + f[18] + "," + f[19] + "," + f[20] +
                   ") is not a unit quaternion");
    r.orientation = q.normalized();
    total += r.mass;
    ledger.rows.push_back(r);
  });
  if (!(std::abs(total - h.feed_mass) <= kLedgerMassTolerance * h.feed_mass))
    fail(first, "feed_mass = " + format_double(h.feed_mass) + " kg but the rows' masses add up to " +
                    format_double(total) + " kg (relative difference " +
                    number_text(std::abs(total - h.feed_mass) / h.feed_mass, 3) + ", allowed 1e-9)");
  return ledger;
}

void write_shapes(const std::string &path, const BodyShapes &shapes) {
  std::string text = "# crush-shapes v" + std::to_string(kShapesVersion) + "\nid,x,y,z\n";
  for (const auto &[id, vertices] : shapes)
    for (const Eigen::Vector3d &p : vertices)
      text += std::to_string(id) + "," + format_double(p.x()) + "," + format_double(p.y()) + "," +
              format_double(p.z()) + "\n";
  write_text_atomically(path, text);
}

BodyShapes read_shapes(const std::string &path) {
  std::ifstream in = open_for_reading(path, "shapes file");
  read_version_line(in, path, "shapes", kShapesVersion);
  const std::vector<std::string> columns = {"id", "x", "y", "z"};
  expect_columns(in, Place{path, 2}, columns);
  BodyShapes shapes;
  for_each_row(in, path, columns, [&](const Place &at, const std::vector<std::string> &f) {
    const long long id = parse_integer(f[0], at, "id");
    shapes[id].emplace_back(parse_double(f[1], at, "x"), parse_double(f[2], at, "y"),
                            parse_double(f[3], at, "z"));
  });
  return shapes;
}

const std::vector<std::string> &event_columns() {
  static const std::vector<std::string> columns = {
      "time", "step",          "kind",         "id",     "generation", "size",      "e_c",
      "energy_before", "energy_after", "damage", "t10",        "fragments", "fines_mass",
      "e_loaded", "e_jump", "e_inherited", "wall_contacts", "body_contacts",
      "cycle", "onset_time", "onset_speed", "onset_angle", "onset_x", "onset_y", "onset_z",
      "onset_wall"};
  return columns;
}

CycleOnset CycleOnset::at(double time, const Eigen::Vector3d &velocity, const Eigen::Vector3d &point,
                          const Eigen::Vector3d &normal, bool wall) {
  CycleOnset onset;
  onset.time = time;
  onset.speed = velocity.norm();
  const double scale = onset.speed * normal.norm();
  if (scale > 0.0)
    onset.angle_deg = std::acos(std::clamp(velocity.dot(normal) / scale, -1.0, 1.0)) * 180.0 / M_PI;
  onset.point = point;
  onset.wall = wall;
  return onset;
}

void write_events(const std::string &path, const std::vector<BreakageEvent> &events) {
  std::string text = "# crush-events v" + std::to_string(kEventsVersion) + "\n" +
                     join(event_columns()) + "\n";
  for (const BreakageEvent &e : events)
    text += join({format_double(e.time), std::to_string(e.step), to_string(e.kind),
                  std::to_string(e.id), std::to_string(e.generation), format_double(e.size),
                  format_double(e.e_c), format_double(e.energy_before),
                  format_double(e.energy_after), format_double(e.damage), format_double(e.t10),
                  std::to_string(e.fragments), format_double(e.fines_mass),
                  format_double(e.e_loaded), format_double(e.e_jump), format_double(e.e_inherited),
                  std::to_string(e.wall_contacts), std::to_string(e.body_contacts),
                  std::to_string(e.cycle), e.onset.known() ? format_double(e.onset.time) : "",
                  format_double(e.onset.speed), format_double(e.onset.angle_deg),
                  format_double(e.onset.point.x()), format_double(e.onset.point.y()),
                  format_double(e.onset.point.z()), e.onset.wall ? "1" : "0"}) +
            "\n";
  write_text_atomically(path, text);
}

std::vector<BreakageEvent> read_events(const std::string &path) {
  std::ifstream in = open_for_reading(path, "event log");
  // Version 1 logs have the first 13 columns only, version 2 the first 18 (no cycle onsets).
  const int version = read_version_line(in, path, "events", kEventsVersion, 1).first;
  const bool version_1 = version == 1;
  std::vector<std::string> columns = event_columns();
  if (version < 3) columns.resize(version_1 ? 13 : 18);
  expect_columns(in, Place{path, 2}, columns);
  std::vector<BreakageEvent> events;
  for_each_row(in, path, columns, [&](const Place &at, const std::vector<std::string> &f) {
    BreakageEvent e;
    e.time = parse_double(f[0], at, "time");
    e.step = parse_integer(f[1], at, "step");
    if (f[2] == "damage") e.kind = EventKind::damage;
    else if (f[2] == "breakage") e.kind = EventKind::breakage;
    else fail(at, "kind = '" + f[2] + "', allowed: damage, breakage");
    e.id = parse_integer(f[3], at, "id");
    const long long generation = parse_integer(f[4], at, "generation");
    if (generation < 0 || generation > 1000000) fail(at, "generation = " + f[4] + " must be >= 0");
    e.generation = static_cast<int>(generation);
    e.size = parse_double(f[5], at, "size");
    e.e_c = parse_double(f[6], at, "e_c");
    e.energy_before = parse_double(f[7], at, "energy_before");
    e.energy_after = parse_double(f[8], at, "energy_after");
    e.damage = parse_double(f[9], at, "damage");
    e.t10 = parse_double(f[10], at, "t10");
    const long long fragments = parse_integer(f[11], at, "fragments");
    if (fragments < 0 || fragments > 1000000000) fail(at, "fragments = " + f[11] + " must be >= 0");
    e.fragments = static_cast<int>(fragments);
    e.fines_mass = parse_double(f[12], at, "fines_mass");
    if (!version_1) {
      e.e_loaded = parse_double(f[13], at, "e_loaded");
      e.e_jump = parse_double(f[14], at, "e_jump");
      e.e_inherited = parse_double(f[15], at, "e_inherited");
      const long long walls = parse_integer(f[16], at, "wall_contacts");
      const long long bodies = parse_integer(f[17], at, "body_contacts");
      if (walls < 0 || walls > 1000000) fail(at, "wall_contacts = " + f[16] + " must be >= 0");
      if (bodies < 0 || bodies > 1000000) fail(at, "body_contacts = " + f[17] + " must be >= 0");
      e.wall_contacts = static_cast<int>(walls);
      e.body_contacts = static_cast<int>(bodies);
    }
    if (version >= 3) {
      const long long cycle = parse_integer(f[18], at, "cycle");
      if (cycle < 0 || cycle > 1000000000) fail(at, "cycle = " + f[18] + " must be >= 0");
      e.cycle = static_cast<int>(cycle);
      // An empty onset_time: the cycle's onset is not known (it began before a restart from an
      // older state record).
      if (!f[19].empty()) e.onset.time = parse_double(f[19], at, "onset_time");
      e.onset.speed = parse_double(f[20], at, "onset_speed");
      e.onset.angle_deg = parse_double(f[21], at, "onset_angle");
      if (e.onset.speed < 0.0) fail(at, "onset_speed = " + f[20] + " must be >= 0");
      if (e.onset.angle_deg < 0.0 || e.onset.angle_deg > 180.0)
        fail(at, "onset_angle = " + f[21] + " must be in [0, 180]");
      e.onset.point = Eigen::Vector3d(parse_double(f[22], at, "onset_x"), parse_double(f[23], at, "onset_y"),
                                      parse_double(f[24], at, "onset_z"));
      if (f[25] != "0" && f[25] != "1") fail(at, "onset_wall = '" + f[25] + "', allowed: 0, 1");
      e.onset.wall = f[25] == "1";
    }
    if (e.size <= 0.0) fail(at, "size = " + f[5] + " must be > 0");
    if (e.fines_mass < 0.0) fail(at, "fines_mass = " + f[12] + " must be >= 0");
    if (e.damage < 0.0 || e.damage >= 1.0) fail(at, "damage = " + f[9] + " must be in [0, 1)");
    events.push_back(e);
  });
  return events;
}

}  // namespace crush
