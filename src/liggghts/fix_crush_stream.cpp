#include "liggghts/fix_crush_stream.h"

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "comm.h"
#include "error.h"
#include "modify.h"
#include "update.h"

#include "liggghts/command_crush_feed.h"
#include "liggghts/fix_breakage_tavares.h"
#include "liggghts/restart_record.h"
#include "model/arguments.h"
#include "model/ledger.h"
#include "model/overlap.h"
#include "model/stl.h"
#include "model/text.h"

namespace LAMMPS_NS {

namespace {

constexpr double kNominalSizeMm = 20.0;   // the shape files are at the docs/model.md §4 masses, nominal 20 mm
constexpr double kClearance = 5e-4;       // m between the drawn particle's reach and the tube
constexpr int kAttemptsPerStep = 8;
constexpr double kRestartVersion = 1.0;
constexpr size_t kFedValues = 9, kRowValues = 8;

std::string kg_per_s_text(double rate) {
  return crush::number_text(rate, 4) + " kg/s (" + crush::number_text(rate * 3.6, 4) + " t/h)";
}

}  // namespace

FixCrushStream::FixCrushStream(LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg) {
  try {
    parse(narg, arg);
  } catch (const std::exception &e) {
    fail(e.what());
  }
  vector_flag = 1;
  size_vector = 8;
  global_freq = 1;
  extvector = 0;
  restart_global = 1;
}

void FixCrushStream::fail(const std::string &message) {
  error->all(FLERR, ("fix crush/stream: " + message).c_str());
  std::abort();
}

void FixCrushStream::parse(int narg, char **arg) {
  namespace args = crush::args;
  using args::Range;
  if (narg < 4) throw std::invalid_argument("needs the ID of a fix breakage/tavares, then keyword value pairs");
  breakage_id_ = arg[3];
  std::string rate_unit = "kg/s", pattern;
  bool have_zone = false, have_velocity = false, have_density = false;
  const std::vector<std::string> keywords = {"rate", "rate_unit", "mix", "sizes", "shapes", "density", "zone",
                                             "velocity", "duration", "seed", "spheres", "type", "gravity",
                                             "series_dt", "out"};
  for (args::KeywordArgs a(std::vector<std::string>(arg + 4, arg + narg)); !a.done();) {
    const std::string key = a.keyword();
    int nvalues = 1;
    if (key == "rate") rate_text_ = a.value();
    else if (key == "rate_unit") rate_unit = a.value();
    else if (key == "mix") mix_text_ = a.value();
    else if (key == "sizes") sizes_text_ = a.value();
    else if (key == "shapes") pattern = a.value();
    else if (key == "density") density_ = args::real(key, a.value(), Range::above(0.0), "kg/m^3"), have_density = true;
    else if (key == "velocity") v0_ = args::real(key, a.value(), Range::between(0.0, 100.0), "m/s"), have_velocity = true;
    else if (key == "duration") duration_ = args::real(key, a.value(), Range::above(0.0), "s");
    else if (key == "seed") seed_ = args::integer(key, a.value(), 1);
    else if (key == "spheres") spheres_ = static_cast<int>(args::integer(key, a.value(), 1, 1000));
    else if (key == "type") type_ = static_cast<int>(args::integer(key, a.value(), 1, 1000));
    else if (key == "gravity") gravity_ = args::real(key, a.value(), Range::at_least(0.0), "m/s^2");
    else if (key == "series_dt") series_dt_ = args::real(key, a.value(), Range::above(0.0), "s");
    else if (key == "out") out_dir_ = a.value();
    else if (key == "zone") {
      nvalues = 5;
      a.need(nvalues);
      for (int k = 0; k < 3; ++k) zone_[k] = args::real(key, a.value(k), Range::any(), "m");
      zone_[3] = args::real(key, a.value(3), Range::above(0.0), "m");
      zone_[4] = args::real(key, a.value(4), Range::at_least(0.0), "m");
      have_zone = true;
    } else {
      throw std::invalid_argument(args::unknown_keyword(key, keywords));
    }
    a.next(nvalues);
  }
  for (const auto &[name, given] : {std::pair{"rate", !rate_text_.empty()}, {"mix", !mix_text_.empty()},
                                    {"sizes", !sizes_text_.empty()}, {"shapes", !pattern.empty()},
                                    {"density", have_density}, {"zone", have_zone}, {"velocity", have_velocity}})
    if (!given) throw std::invalid_argument(std::string("keyword ") + name + " is required");
  rate_ = crush::stream::rate_kg_per_s("rate", rate_text_, rate_unit);
  rate_text_ += " " + rate_unit;
  const auto shapes = crush::stream::parse_mix("mix", mix_text_, 1, 7, true, "");
  const auto sizes = crush::stream::parse_mix("sizes", sizes_text_, 1, 100, false, "mm");
  if (pattern.find('%') == std::string::npos)
    throw std::invalid_argument("keyword shapes: '" + pattern + "' has no %; allowed is a file name with % for the shape number");

  // Classes: every shape at every size; reach (farthest vertex from the centroid) fixes where
  // centres may be drawn in the tube.
  std::vector<crush::stream::FeedClass> classes;
  double reach = 0.0;
  std::string widest;
  for (const auto &s : shapes) {
    const int shape = static_cast<int>(s.value);
    std::string file = pattern;
    file.replace(file.find('%'), 1, std::to_string(shape));
    std::vector<Eigen::Vector3d> points;
    for (const crush::Triangle &t : crush::read_stl(file))
      for (const Eigen::Vector3d *v : {&t.a, &t.b, &t.c}) points.push_back(*v);
    const crush::ConvexPolyhedron nominal = crush::ConvexPolyhedron::from_points(points);
    const Eigen::Vector3d centroid = nominal.mass_properties(density_).centroid;
    for (const auto &z : sizes) {
      const double scale = z.value / kNominalSizeMm;
      crush::ConvexPolyhedron placed = nominal.transformed(Eigen::Matrix3d::Identity(), -centroid).scaled(scale);
      const double own_reach = placed.reach();
      if (own_reach > reach) reach = own_reach, widest = "particle " + std::to_string(shape) + " at " + crush::number_text(z.value, 6) + " mm";
      classes.push_back({shape, z.value, placed.volume() * density_, s.fraction * z.fraction});
      class_shapes_.push_back(std::move(placed));
      if (own_reach + kClearance >= zone_[3]) {
        const double largest = kNominalSizeMm * (zone_[3] - kClearance) / (own_reach / scale);
        throw std::invalid_argument("keyword sizes: '" + sizes_text_ + "' is not allowed: particle " + std::to_string(shape) +
                                    " at " + crush::number_text(z.value, 6) + " mm reaches " + crush::number_text(own_reach * 1e3, 4) +
                                    " mm from its centre, the feed zone's radius is " + crush::number_text(zone_[3] * 1e3, 4) +
                                    " mm; allowed for this shape are sizes below " + crush::number_text(largest, 4) + " mm");
      }
    }
  }
  mix_ = crush::stream::FeedMix(classes);
  draw_radius_ = zone_[3] - reach - kClearance;

  // The tube admits one particle per fall through twice the widest reach (the previous one must
  // clear the start before the next fits beside it).
  const double clear = crush::stream::fall_time(2.0 * reach, v0_, gravity_);
  const double largest_rate = mix_.mean_mass() / clear;
  if (!(v0_ > 0.0 || gravity_ > 0.0))
    throw std::invalid_argument("keywords velocity and gravity: both 0: the particles would never leave the feed zone; allowed is velocity > 0 or gravity > 0");
  if (rate_ > largest_rate)
    throw std::invalid_argument("keyword rate: " + rate_text_ + " is not allowed: the feed tube (radius " +
                                crush::number_text(zone_[3] * 1e3, 4) + " mm) takes one particle every " +
                                crush::number_text(clear, 3) + " s at " + crush::number_text(v0_, 4) + " m/s (" + widest +
                                " must fall " + crush::number_text(2e3 * reach, 3) + " mm before the next fits); allowed is above 0 and at most " +
                                kg_per_s_text(largest_rate) + " for this mix; raise velocity for more");
  retry_wait_ = 0.05 * clear;
}

int FixCrushStream::setmask() { return FixConst::END_OF_STEP; }

void FixCrushStream::init() {
  const int ifix = modify->find_fix(breakage_id_.c_str());
  breakage_ = ifix < 0 ? nullptr : dynamic_cast<FixBreakageTavares *>(modify->fix[ifix]);
  if (!breakage_) fail("no fix breakage/tavares with ID " + breakage_id_);
  if (ifix > modify->find_fix(id)) fail("define it after fix " + breakage_id_ + " (the breakage fix must see each step first)");
  contact_ = modify->find_fix_style_strict("crush/contact", 0);
  if (comm->me == 0 && screen && clock_ == 0.0)
    fprintf(screen, "crush/stream: %s of mix %s, sizes %s mm: mean particle %.4g g, %.4g particles/s, centres within %.3g mm of the axis\n",
            rate_text_.c_str(), mix_text_.c_str(), sizes_text_.c_str(), mix_.mean_mass() * 1e3, rate_ / mix_.mean_mass(),
            draw_radius_ * 1e3);
}

void FixCrushStream::end_of_step() {
  clock_ += update->dt;
  feed_due();
  if (clock_ + 1e-12 >= next_row_) {
    rows_.push_back(row_now());
    while (next_row_ <= clock_ + 1e-12) next_row_ += series_dt_;
  }
}

// Feeds every particle that is due (mass fed <= rate × clock, within the feed's duration) and whose
// start is free; a start that overlaps is drawn again.
void FixCrushStream::feed_due() {
  std::vector<crush::ConvexPolyhedron> this_step;
  int tries = 0;
  while ((duration_ < 0.0 || mass_fed_ < rate_ * duration_) && mass_fed_ <= rate_ * clock_ && clock_ >= next_try_) {
    const crush::stream::FeedDraw draw = mix_.draw(static_cast<std::uint64_t>(seed_), fed_, attempt_, draw_radius_, zone_[4]);
    const crush::stream::FeedClass &klass = mix_.classes()[draw.klass];
    const Eigen::Matrix3d rotation = draw.orientation.normalized().toRotationMatrix();
    const Eigen::Vector3d centre = Eigen::Vector3d(zone_[0], zone_[1], zone_[2]) + draw.offset;
    const crush::ConvexPolyhedron placed = class_shapes_[draw.klass].transformed(rotation, centre);
    bool free = crush::glue::first_overlap(lmp, placed).empty();
    for (const crush::ConvexPolyhedron &other : this_step) free = free && !crush::polyhedra_overlap(placed, other);
    if (!free) {
      ++attempt_;
      if (++tries >= kAttemptsPerStep) next_try_ = clock_ + retry_wait_;
      if (tries >= kAttemptsPerStep) break;
      continue;
    }
    FixBreakageTavares::Feed particle;
    particle.shape = class_shapes_[draw.klass];
    particle.density = density_;
    particle.spheres = spheres_;
    particle.atom_type = type_;
    particle.pose.rotation = rotation;
    particle.pose.centre = centre;
    particle.pose.velocity = Eigen::Vector3d(0.0, 0.0, -v0_);
    const long long body = breakage_->add_feed(particle);
    largest_lag_ = std::max(largest_lag_, clock_ - mass_fed_ / rate_);
    feeds_.push_back({static_cast<double>(fed_), static_cast<double>(body), clock_, static_cast<double>(klass.shape),
                      klass.size_mm, klass.mass, centre.x(), centre.y(), centre.z()});
    this_step.push_back(placed);
    mass_fed_ += klass.mass;
    energy_fed_ += klass.mass * (0.5 * v0_ * v0_ + gravity_ * centre.z());
    ++fed_;
    attempt_ = 0;
  }
}

FixCrushStream::SeriesRow FixCrushStream::row_now() {
  const crush::tavares::Population &population = breakage_->population();
  double discharged = population.fines_mass();
  int simulated = 0;
  for (const auto &[id, body] : population.bodies()) {
    if (body.fate == crush::tavares::Fate::simulated) ++simulated;
    else discharged += body.mass;
  }
  const double work = contact_ ? contact_->compute_vector(4) : 0.0;
  return {clock_, static_cast<double>(fed_), mass_fed_, population.total_mass() - discharged, discharged,
          static_cast<double>(simulated), static_cast<double>(population.breakage_events()), work};
}

void FixCrushStream::post_run() { write_outputs(); }

void FixCrushStream::write_outputs() {
  if (comm->me != 0) return;
  using crush::number_text;
  std::string head = "rate=" + number_text(rate_) + " rate_given=" + rate_text_.substr(0, rate_text_.find(' ')) +
                     "_" + rate_text_.substr(rate_text_.find(' ') + 1) + " mix=" + mix_text_ + " sizes=" + sizes_text_ +
                     " seed=" + std::to_string(seed_) + " duration=" + number_text(duration_) + " series_dt=" +
                     number_text(series_dt_) + " time=" + number_text(clock_);
  std::string feed = "# crush-feed v1 " + head + "\nk,id,time,shape,size_mm,mass,x,y,z\n";
  for (const FedParticle &f : feeds_)
    feed += std::to_string(static_cast<long long>(f.k)) + "," + std::to_string(static_cast<long long>(f.id)) + "," +
            number_text(f.time) + "," + std::to_string(static_cast<int>(f.shape)) + "," + number_text(f.size_mm) + "," +
            number_text(f.mass) + "," + number_text(f.x) + "," + number_text(f.y) + "," + number_text(f.z) + "\n";
  std::string series = "# crush-stream v1 " + head +
                       "\ntime,fed,fed_mass,holdup_mass,discharged_mass,simulated_bodies,breakage_events,wall_work\n";
  for (const SeriesRow &r : rows_)
    series += number_text(r.time) + "," + std::to_string(static_cast<long long>(r.fed)) + "," + number_text(r.fed_mass) +
              "," + number_text(r.holdup) + "," + number_text(r.discharged) + "," +
              std::to_string(static_cast<long long>(r.bodies)) + "," +
              std::to_string(static_cast<long long>(r.breakage_events)) + "," + number_text(r.work) + "\n";
  try {
    crush::write_text_atomically(out_dir_ + "/feed.csv", feed);
    crush::write_text_atomically(out_dir_ + "/stream.csv", series);
  } catch (const std::exception &e) {
    error->one(FLERR, (std::string("fix crush/stream: ") + e.what()).c_str());
  }
}

double FixCrushStream::compute_vector(int n) {
  if (n <= 3) {
    const SeriesRow r = row_now();
    const double values[4] = {r.fed, r.fed_mass, r.holdup, r.discharged};
    return values[n];
  }
  const double lag = std::max(0.0, clock_ - mass_fed_ / rate_);
  if (n == 7) return rate_;
  return n == 4 ? lag : n == 5 ? largest_lag_ : energy_fed_;
}

void FixCrushStream::write_restart(FILE *fp) {
  if (comm->me != 0) return;
  std::vector<double> state = {kRestartVersion, clock_, mass_fed_, next_try_, next_row_, largest_lag_, energy_fed_,
                               static_cast<double>(fed_), static_cast<double>(attempt_),
                               static_cast<double>(feeds_.size()), static_cast<double>(rows_.size())};
  for (const FedParticle &f : feeds_) state.insert(state.end(), &f.k, &f.k + kFedValues);
  for (const SeriesRow &r : rows_) state.insert(state.end(), &r.time, &r.time + kRowValues);
  crush::glue::write_counted_record(fp, state);
}

void FixCrushStream::restart(char *buf) {
  const auto [s, count] = crush::glue::read_counted_record(buf);
  if (count < 11 || s[0] != kRestartVersion) fail("the restart file holds a stream state of another version; rerun from the start");
  clock_ = s[1], mass_fed_ = s[2], next_try_ = s[3], next_row_ = s[4], largest_lag_ = s[5], energy_fed_ = s[6];
  fed_ = std::llround(s[7]);
  attempt_ = static_cast<int>(std::llround(s[8]));
  const size_t nfeeds = static_cast<size_t>(std::llround(s[9])), nrows = static_cast<size_t>(std::llround(s[10]));
  if (count != 11 + nfeeds * kFedValues + nrows * kRowValues) fail("the stream state in the restart file is truncated");
  const double *p = s + 11;
  feeds_.resize(nfeeds);
  rows_.resize(nrows);
  for (FedParticle &f : feeds_) std::copy(p, p + kFedValues, &f.k), p += kFedValues;
  for (SeriesRow &r : rows_) std::copy(p, p + kRowValues, &r.time), p += kRowValues;
}

}  // namespace LAMMPS_NS
