// crush-shape: builds the docs/model.md §4 particles (or a free shape) and writes, per particle,
// the STL surface, the LIGGGHTS multisphere template (`spheres file` of fix
// particletemplate/multisphere) and a JSON metadata file (mass, volume, inertia, sizes, clump
// quality). All in metres, centred on the centroid, x = length, y = width, z = height.
#include "model/clump.h"
#include "model/shape_generator.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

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

void build(const crush::ShapeSpec &spec, const std::string &name, int spheres_per_particle,
           const std::string &out_dir, int particle) {
  const crush::GeneratedShape shape = crush::generate_shape(spec);
  const crush::ConvexPolyhedron &p = shape.polyhedron;
  const std::vector<crush::Sphere> spheres = crush::fill(p, spheres_per_particle);
  const crush::ClumpQuality quality = crush::clump_quality(p, spheres);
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
                spheres_per_particle, m.mass, name.c_str());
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
  j["spheres"] = spheres_per_particle;
  j["clump_coverage"] = quality.coverage;
  j["clump_largest_surface_gap"] = quality.largest_surface_gap;
  write_text_atomically(base + ".json", j.dump(2) + "\n");
  std::printf("%s: faces %zu  H %.4f  V %.4f  mass %.6g kg  d_eq %.3f mm  d_sieve %.3f mm  "
              "a b c %.2f %.2f %.2f mm  coverage %.3f  gap %.2f mm\n",
              name.c_str(), p.faces().size(), shape.H, shape.V, m.mass, 1e3 * p.equivalent_diameter(),
              1e3 * p.sieve_size(), 1e3 * abc[0], 1e3 * abc[1], 1e3 * abc[2], quality.coverage,
              1e3 * quality.largest_surface_gap);
}

}  // namespace

int main(int argc, char **argv) {
  CLI::App app{"Builds the seven particle shapes of docs/model.md §4: STL, multisphere template "
               "and metadata JSON"};
  int particle = 0;
  bool all = false;
  std::string out_dir = "input/shapes", name = "shape";
  int spheres = 30;
  std::optional<double> H, V, mass, density;
  std::optional<int> faces;
  app.add_option("--particle", particle, "particle (docs/model.md §4)")->check(CLI::Range(1, 7));
  app.add_flag("--all", all, "all seven particles");
  app.add_option("--out", out_dir, "output folder (created if missing)");
  app.add_option("--name", name, "file name stem of a free shape (without --particle/--all)");
  app.add_option("--spheres", spheres, "spheres per multisphere template")->check(CLI::PositiveNumber);
  app.add_option("--H", H, "height/length (overrides the row)")->check(CLI::PositiveNumber);
  app.add_option("--V", V, "width/length (overrides the row)")->check(CLI::PositiveNumber);
  app.add_option("--faces", faces, "number of faces C (>= 6)")->check(CLI::Range(6, 100000));
  app.add_option("--mass", mass, "mass in kg")->check(CLI::PositiveNumber);
  app.add_option("--density", density, "density in kg/m3 (default 2700)")->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);

  try {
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
        build(with_overrides(crush::spec_particle(k)), "particle" + std::to_string(k), spheres,
              out_dir, k);
    } else if (particle != 0) {
      build(with_overrides(crush::spec_particle(particle)), "particle" + std::to_string(particle),
            spheres, out_dir, particle);
    } else {
      if (!H || !V || !faces || !mass)
        throw std::runtime_error("a free shape needs --H, --V, --faces and --mass "
                                 "(or use --particle 1..7 or --all)");
      build(with_overrides(crush::ShapeSpec{}), name, spheres, out_dir, 0);
    }
  } catch (const std::exception &e) {
    std::cerr << "crush-shape: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
