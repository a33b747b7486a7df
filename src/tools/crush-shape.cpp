// crush-shape: builds the docs/model.md §4 particles (or a free shape) and writes, per particle,
// the STL surface, the LIGGGHTS multisphere template (`spheres file` of fix
// particletemplate/multisphere) and a JSON metadata file (mass, volume, inertia, sizes, the clump's
// fidelity to the polyhedron). All in metres, centred on the centroid, x = length, y = width,
// z = height. `crush-shape --fidelity DIR` writes instead the fidelity table of docs/model.md §3.10
// (the seven particles and typical Voronoi fragments, both clump methods).
#include "model/clump.h"
#include "model/clump_fidelity.h"
#include "model/shape_generator.h"
#include "model/voronoi_split.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <stdexcept>

namespace {

void write_text_atomically(const std::string &path, const std::string &text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out || !(out << text) || !out.flush()) throw std::runtime_error("cannot write " + tmp);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw std::runtime_error("cannot rename " + tmp + " to " + path);
}

nlohmann::json vector_json(const Eigen::Vector3d &v) { return {v.x(), v.y(), v.z()}; }

const char *method_name(crush::ClumpMethod method) {
  return method == crush::ClumpMethod::surface ? "surface" : "cover";
}

nlohmann::json fidelity_json(const crush::ClumpFidelity &f) {
  return {{"size", f.size},
          {"volume_covered", f.volume_covered},
          {"hausdorff", f.hausdorff},
          {"polyhedron_to_clump", f.polyhedron_to_clump},
          {"clump_to_polyhedron", f.clump_to_polyhedron},
          {"clump_reach", f.clump_reach},
          {"clump_dip", f.clump_dip},
          {"mean_distance", f.mean_distance},
          {"wall_orientations", f.orientations},
          {"contact_distance_error_mean", f.contact_distance_error_mean},
          {"contact_distance_error_max", f.contact_distance_error_max},
          {"contact_point_error_mean", f.contact_point_error_mean},
          {"contact_point_error_max", f.contact_point_error_max},
          {"units", "m; volume_covered a fraction of the polyhedron's volume"}};
}

// A clump of the fidelity table: its method and whether its spheres may reach out of the body.
struct ClumpKind {
  crush::ClumpMethod method;
  crush::Reach reach;
  const char *name;
};
const ClumpKind kCover{crush::ClumpMethod::cover, crush::Reach::inside, "cover"};
const ClumpKind kSurfaceInside{crush::ClumpMethod::surface, crush::Reach::inside, "surface_inside"};
const ClumpKind kSurfaceReaching{crush::ClumpMethod::surface, crush::Reach::out, "surface_reaching"};

// One row of the fidelity table: the measures relative to the size (except the volume covered).
std::string fidelity_row(const std::string &body, const ClumpKind &kind, int requested,
                         size_t spheres, const crush::ClumpFidelity &f, double seconds) {
  char row[400];
  const double L = f.size;
  std::snprintf(row, sizeof row, "%s,%s,%d,%zu,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.3f\n",
                body.c_str(), kind.name, requested, spheres, 1e3 * L, f.volume_covered,
                f.hausdorff / L, f.polyhedron_to_clump / L, f.clump_to_polyhedron / L, f.clump_reach / L,
                f.clump_dip / L, f.mean_distance / L,
                f.contact_distance_error_mean / L, f.contact_distance_error_max / L,
                f.contact_point_error_mean / L, f.contact_point_error_max / L, seconds);
  return row;
}

// The fidelity table: the seven particles at 8, 20, 40 and 50 spheres, and the cells of a typical
// split of particle 5 (12 cells, volumes 1:2:...:12, the small ones at its lowest vertex, seed 1)
// at 8, 20 and 50: the cover and the surface clump, with its spheres inside (fragments) and, for
// the particles, reaching out (a fed particle). fidelity.csv has a row per body, fidelity.md the
// summary.
void fidelity_table(const std::string &out_dir) {
  const std::string header =
      "body,method,requested,spheres,size_mm,volume_covered,hausdorff,polyhedron_to_clump,"
      "clump_to_polyhedron,clump_reach,clump_dip,mean_distance,contact_distance_error_mean,contact_distance_error_max,"
      "contact_point_error_mean,contact_point_error_max,seconds\n";
  std::string csv = "# crush-shape --fidelity: distances relative to the body's size (volume-equivalent "
                    "diameter); seconds to build the clump\n" + header;
  std::string md =
      "# Clump fidelity (crush-shape --fidelity)\n\nDistances in % of the body's size (volume-equivalent "
      "diameter); wall: a flat wall from 1000 directions (seed 1), contact-distance and contact-point "
      "errors, mean / max. Fragments: mean over the 12 cells of a split of particle 5 (max in brackets).\n\n"
      "clump→poly is the larger of reach (how far the clump reaches out of the body) and dip (how deep "
      "its outer surface dips into it between spheres).\n\n"
      "| body | method | spheres | volume covered | Hausdorff | poly→clump | clump→poly | reach | dip | mean | "
      "wall distance | wall point |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  const auto timed = [](const ClumpKind &kind, const crush::ConvexPolyhedron &p, int n, double &seconds) {
    const auto start = std::chrono::steady_clock::now();
    std::vector<crush::Sphere> s = crush::fill_by(kind.method, p, n, nullptr, kind.reach);
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return s;
  };
  const auto pct = [](double x) {
    char b[32];
    std::snprintf(b, sizeof b, "%.1f", 100.0 * x);
    return std::string(b);
  };
  const auto md_row = [&](const std::string &body, const ClumpKind &kind, const std::string &spheres,
                          const std::vector<crush::ClumpFidelity> &fs) {
    const auto stat = [&](double crush::ClumpFidelity::*field, bool relative) {
      double mean = 0.0, max = 0.0;
      for (const crush::ClumpFidelity &f : fs) {
        const double x = relative ? f.*field / f.size : f.*field;
        mean += x / static_cast<double>(fs.size());
        max = std::max(max, x);
      }
      return fs.size() == 1 ? pct(mean) : pct(mean) + " (" + pct(max) + ")";
    };
    const auto wall = [&](double crush::ClumpFidelity::*mean, double crush::ClumpFidelity::*max) {
      return stat(mean, true) + " / " + stat(max, true);
    };
    md += "| " + body + " | " + kind.name + " | " + spheres + " | " +
          stat(&crush::ClumpFidelity::volume_covered, false) + " | " + stat(&crush::ClumpFidelity::hausdorff, true) +
          " | " + stat(&crush::ClumpFidelity::polyhedron_to_clump, true) + " | " +
          stat(&crush::ClumpFidelity::clump_to_polyhedron, true) + " | " +
          stat(&crush::ClumpFidelity::clump_reach, true) + " | " + stat(&crush::ClumpFidelity::clump_dip, true) +
          " | " + stat(&crush::ClumpFidelity::mean_distance, true) + " | " +
          wall(&crush::ClumpFidelity::contact_distance_error_mean, &crush::ClumpFidelity::contact_distance_error_max) +
          " | " + wall(&crush::ClumpFidelity::contact_point_error_mean, &crush::ClumpFidelity::contact_point_error_max) +
          " |\n";
  };
  for (int k = 1; k <= 7; ++k) {
    const crush::ConvexPolyhedron p = crush::generate_shape(crush::spec_particle(k)).polyhedron;
    for (const ClumpKind &kind : {kCover, kSurfaceInside, kSurfaceReaching})
      for (const int n : {8, 20, 40, 50}) {
        double seconds = 0.0;
        const std::vector<crush::Sphere> s = timed(kind, p, n, seconds);
        const crush::ClumpFidelity f = crush::clump_fidelity(p, s);
        const std::string body = "particle" + std::to_string(k);
        csv += fidelity_row(body, kind, n, s.size(), f, seconds);
        md_row(body, kind, std::to_string(s.size()), {f});
      }
  }
  const crush::ConvexPolyhedron parent = crush::generate_shape(crush::spec_particle(5)).polyhedron;
  Eigen::Vector3d lowest = parent.vertices().front();
  for (const Eigen::Vector3d &v : parent.vertices())
    if (v.z() < lowest.z()) lowest = v;
  std::vector<double> volumes;
  for (int i = 1; i <= 12; ++i) volumes.push_back(i);
  const std::vector<crush::ConvexPolyhedron> cells = crush::split(parent, volumes, lowest, 1u);
  for (const ClumpKind &kind : {kCover, kSurfaceInside})
    for (const int n : {8, 20, 50}) {
      std::vector<crush::ClumpFidelity> fs;
      size_t spheres = 0;
      for (size_t c = 0; c < cells.size(); ++c) {
        double seconds = 0.0;
        const std::vector<crush::Sphere> s = timed(kind, cells[c], n, seconds);
        fs.push_back(crush::clump_fidelity(cells[c], s));
        spheres += s.size();
        csv += fidelity_row("fragment" + std::to_string(c + 1), kind, n, s.size(), fs.back(), seconds);
      }
      char mean_count[32];
      std::snprintf(mean_count, sizeof mean_count, "%.1f", static_cast<double>(spheres) / cells.size());
      md_row("fragments of particle 5", kind, mean_count, fs);
    }
  write_text_atomically(out_dir + "/fidelity.csv", csv);
  write_text_atomically(out_dir + "/fidelity.md", md);
  std::printf("crush-shape: wrote %s/fidelity.csv and fidelity.md\n", out_dir.c_str());
}

void build(const crush::ShapeSpec &spec, const std::string &name, int spheres_per_particle,
           crush::ClumpMethod method, const std::string &out_dir, int particle) {
  const crush::GeneratedShape shape = crush::generate_shape(spec);
  const crush::ConvexPolyhedron &p = shape.polyhedron;
  // A fed particle's clump: the surface clump's spheres reach out of it (docs/model.md §3.10).
  const std::vector<crush::Sphere> spheres = method == crush::ClumpMethod::surface
                                                 ? crush::fill_surface(p, spheres_per_particle, nullptr, crush::Reach::out)
                                                 : crush::fill(p, spheres_per_particle);
  const crush::ClumpFidelity fidelity = crush::clump_fidelity(p, spheres);
  const crush::MassProperties m = p.mass_properties(spec.density);
  const Eigen::Vector3d abc = p.principal_dimensions();
  const std::string base = out_dir + "/" + name;

  crush::write_stl(base + ".stl", p.to_mesh(), name);
  char header[400];
  std::snprintf(header, sizeof header,
                "%s: crush-shape H=%g V=%g faces=%d mass=%g kg density=%g kg/m3\n"
                "%d spheres x y z r (m), body frame centred on the centroid; use with\n"
                "mass %.9g inertia_tensor from %s.json (spheres are the contact shape only)",
                name.c_str(), spec.H, spec.V, spec.faces, spec.mass, spec.density,
                static_cast<int>(spheres.size()), m.mass, name.c_str());
  crush::write_multisphere(base + ".multisphere", spheres, header);

  nlohmann::json j;
  j["generator"] = "crush-shape (C tangent planes of an ellipsoid at a Fibonacci sphere)";
  if (particle > 0) j["particle"] = particle;
  j["target"] = {{"H", spec.H}, {"V", spec.V}, {"faces", spec.faces}, {"mass", spec.mass},
                 {"density", spec.density}};
  j["H"] = shape.H;
  j["V"] = shape.V;
  j["faces"] = p.faces().size();
  j["vertices"] = p.vertices().size();
  j["mass"] = m.mass;
  j["volume"] = m.volume;
  j["density"] = spec.density;
  j["extents_xyz"] = vector_json(p.extents());
  j["a_b_c"] = vector_json(abc);
  j["d_eq"] = p.equivalent_diameter();
  j["d_sieve"] = p.sieve_size();
  const Eigen::Matrix3d &I = m.inertia;
  j["inertia_tensor"] = {I(0, 0), I(0, 1), I(0, 2), I(1, 1), I(1, 2), I(2, 2)};
  j["inertia_tensor_order"] = "Ixx Ixy Ixz Iyy Iyz Izz (kg m2, about the centroid)";
  j["principal_moments"] = vector_json(m.principal_moments);
  j["principal_axes"] = {vector_json(m.principal_axes.col(0)), vector_json(m.principal_axes.col(1)),
                         vector_json(m.principal_axes.col(2))};
  j["ellipsoid_semi_axes_relative"] = vector_json(shape.semi_axes);
  j["spheres"] = spheres.size();
  j["clump"] = method_name(method);
  j["clump_coverage"] = fidelity.volume_covered;
  j["clump_largest_surface_gap"] = fidelity.polyhedron_to_clump;
  j["clump_fidelity"] = fidelity_json(fidelity);
  write_text_atomically(base + ".json", j.dump(2) + "\n");
  std::printf("%s: faces %zu  H %.4f  V %.4f  mass %.6g kg  d_eq %.3f mm  d_sieve %.3f mm  "
              "a b c %.2f %.2f %.2f mm  clump %zu (%s): covered %.3f  Hausdorff %.2f mm (%.1f %%)  mean %.2f mm  "
              "wall distance %.2f/%.2f mm  point %.2f/%.2f mm\n",
              name.c_str(), p.faces().size(), shape.H, shape.V, m.mass, 1e3 * p.equivalent_diameter(),
              1e3 * p.sieve_size(), 1e3 * abc[0], 1e3 * abc[1], 1e3 * abc[2], spheres.size(), method_name(method),
              fidelity.volume_covered, 1e3 * fidelity.hausdorff, 100.0 * fidelity.hausdorff / fidelity.size,
              1e3 * fidelity.mean_distance, 1e3 * fidelity.contact_distance_error_mean,
              1e3 * fidelity.contact_distance_error_max, 1e3 * fidelity.contact_point_error_mean,
              1e3 * fidelity.contact_point_error_max);
}

}  // namespace

int main(int argc, char **argv) {
  CLI::App app{"Builds the seven particle shapes of docs/model.md §4: STL, multisphere template "
               "and metadata JSON"};
  int particle = 0;
  bool all = false;
  std::string out_dir = "input/shapes", name = "shape";
  int spheres = 30;
  std::string clump = "cover", fidelity_dir;
  std::optional<double> H, V, mass, density;
  std::optional<int> faces;
  app.add_option("--particle", particle, "particle (docs/model.md §4)")->check(CLI::Range(1, 7));
  app.add_flag("--all", all, "all seven particles");
  app.add_option("--out", out_dir, "output folder (created if missing)");
  app.add_option("--name", name, "file name stem of a free shape (without --particle/--all)");
  app.add_option("--spheres", spheres, "spheres per multisphere template")->check(CLI::PositiveNumber);
  app.add_option("--clump", clump, "how the template's clump is built: cover (default) or surface (docs/model.md §3.10)");
  app.add_option("--fidelity", fidelity_dir,
                 "write only the clump fidelity table (fidelity.csv, fidelity.md) to this folder");
  app.add_option("--H", H, "height/length (overrides the row)")->check(CLI::PositiveNumber);
  app.add_option("--V", V, "width/length (overrides the row)")->check(CLI::PositiveNumber);
  app.add_option("--faces", faces, "number of faces C (>= 6)")->check(CLI::Range(6, 100000));
  app.add_option("--mass", mass, "mass in kg")->check(CLI::PositiveNumber);
  app.add_option("--density", density, "density in kg/m3 (default 2700)")->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);

  try {
    const crush::ClumpMethod method = crush::parse_clump_method("--clump", clump);
    if (!fidelity_dir.empty()) {
      std::filesystem::create_directories(fidelity_dir);
      fidelity_table(fidelity_dir);
      return 0;
    }
    std::filesystem::create_directories(out_dir);
    const auto with_overrides = [&](crush::ShapeSpec s) {
      if (H) s.H = *H;
      if (V) s.V = *V;
      if (faces) s.faces = *faces;
      if (mass) s.mass = *mass;
      if (density) s.density = *density;
      return s;
    };
    if (all && particle != 0) throw std::runtime_error("--all and --particle exclude each other");
    if (all) {
      for (int k = 1; k <= 7; ++k)
        build(with_overrides(crush::spec_particle(k)), "particle" + std::to_string(k), spheres, method,
              out_dir, k);
    } else if (particle != 0) {
      build(with_overrides(crush::spec_particle(particle)), "particle" + std::to_string(particle),
            spheres, method, out_dir, particle);
    } else {
      if (!H || !V || !faces || !mass)
        throw std::runtime_error("a free shape needs --H, --V, --faces and --mass "
                                 "(or use --particle 1..7 or --all)");
      build(with_overrides(crush::ShapeSpec{}), name, spheres, method, out_dir, 0);
    }
  } catch (const std::exception &e) {
    std::cerr << "crush-shape: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
