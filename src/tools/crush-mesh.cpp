// crush-mesh: writes the STL meshes (metres) of the rotary impact tester (docs/model.md §6.1) and
// of the impact plate (§6.2), plus tester.in, a LIGGGHTS include with the derived dimensions the
// decks use.
#include "model/tester_geometry.h"

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <stdexcept>

namespace {

void write_layout(const std::string &path, const crush::TesterParameters &p, const std::string &command) {
  const crush::TesterLayout l = crush::layout(p);
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out) throw std::runtime_error("cannot write " + tmp);
    out << std::setprecision(12) << "# Dimensions of the tester meshes in this folder (metres), written by:\n#   "
        << command << "\n# Do not edit: regenerate with crush-mesh.\n";
    auto var = [&](const char *name, double value, const char *what) {
      out << "variable " << std::left << std::setw(18) << name << " equal " << std::setw(16) << value << " # "
          << what << "\n";
    };
    var("rim_radius", l.rim_radius, "R, rotor rim (pipe ends)");
    var("entry_radius", l.entry_radius, "r0, where the pipe bores start");
    var("bore_radius", l.bore_radius, "inscribed radius of the pipe bores");
    var("pipe_axis_z", l.pipe_axis_z, "height of the pipe axes (bore floor at z = 0)");
    var("rotor_bottom_z", l.disc_bottom_z, "bottom of the rotor disc");
    var("rotor_top_z", l.top_plate_top_z, "top of the rotor top plate");
    var("inlet_radius", p.inlet_diameter / 2, "feed inlet of the top plate");
    var("cone_height", p.cone_height, "dividing cone");
    var("anvil_tip_radius", l.anvil_tip_radius, "inner ends of the impact faces");
    var("anvil_root_radius", l.anvil_root_radius, "outer ends of the impact faces");
    var("base_radius", l.base_radius, "involute base circle of the impact faces");
    var("chamber_radius", p.chamber_diameter / 2, "outer wall");
    var("chamber_floor_z", p.chamber_floor, "top of the floor");
    var("chamber_lid_z", p.chamber_lid, "bottom of the lid");
    var("feed_radius", p.feed_inner_diameter / 2, "inner radius of the feed tube");
    var("feed_bottom_z", p.feed_bottom, "lower end of the feed tube");
    var("feed_top_z", p.feed_top, "upper end of the feed tube");
    var("plate_half_size", p.plate_size / 2, "impact plate, top face at z = 0");
    if (!out.flush()) throw std::runtime_error("cannot write " + tmp);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw std::runtime_error("cannot rename " + tmp + " to " + path);
}

}  // namespace

int main(int argc, char **argv) {
  crush::TesterParameters p;
  std::string out_dir = "meshes";
  CLI::App app{"crush-mesh: STL meshes (metres) of the rotary impact tester and the impact plate "
               "(docs/model.md §6.1, §6.2). Defaults are those of §6.1. z is the rotor axis; "
               "z = 0 the floor of the rotor's central chamber; the rotor turns counter-clockwise "
               "seen from above."};
  app.add_option("--out", out_dir, "output folder (must exist)")->capture_default_str();
  auto length = [&](const char *name, double &value, const char *what) {
    app.add_option(name, value, std::string(what) + " [m]")->capture_default_str();
  };
  length("--rotor-diameter", p.rotor_diameter, "rotor diameter (rim of the pipes)");
  length("--rotor-height", p.rotor_height, "rotor height, bottom of disc to top of top plate");
  length("--inlet-diameter", p.inlet_diameter, "feed inlet in the top plate (also the cone's base)");
  length("--cone-height", p.cone_height, "dividing cone height");
  length("--pipe-diameter", p.pipe_diameter, "acceleration pipe bore (inscribed circle)");
  app.add_option("--pipe-count", p.pipe_count, "number of acceleration pipes")->capture_default_str();
  app.add_option("--pipe-sides", p.pipe_sides, "sides of the bore polygon (multiple of 4)")->capture_default_str();
  length("--pipe-wall", p.pipe_wall, "pipe wall thickness");
  length("--disc-thickness", p.disc_thickness, "rotor bottom disc thickness");
  length("--entry-clearance", p.entry_clearance, "gap between neighbouring pipe mouths");
  app.add_option("--anvil-count", p.anvil_count, "number of anvils")->capture_default_str();
  length("--anvil-diameter", p.anvil_diameter, "circle through the anvil tips");
  app.add_option("--spread-angle", p.spread_angle, "angular pitch of one tooth profile [deg]")->capture_default_str();
  app.add_option("--back-angle", p.back_angle, "part of the spread taken by the tooth's back [deg]")
      ->capture_default_str();
  app.add_option("--face-segments", p.face_segments, "chords per involute face")->capture_default_str();
  length("--base-radius", p.base_radius, "involute base circle (0: from the frictionless exit angle)");
  length("--chamber-diameter", p.chamber_diameter, "outer wall of the crushing chamber");
  app.add_option("--chamber-floor", p.chamber_floor, "z of the top of the floor [m]")->capture_default_str();
  app.add_option("--chamber-lid", p.chamber_lid, "z of the bottom of the lid [m]")->capture_default_str();
  length("--slab-thickness", p.slab_thickness, "floor and lid thickness");
  length("--feed-inner-diameter", p.feed_inner_diameter, "feed tube bore");
  length("--feed-wall", p.feed_wall, "feed tube wall");
  app.add_option("--feed-bottom", p.feed_bottom, "z of the feed tube's lower end [m]")->capture_default_str();
  app.add_option("--feed-top", p.feed_top, "z of the feed tube's upper end [m]")->capture_default_str();
  length("--plate-size", p.plate_size, "impact plate side");
  length("--plate-thickness", p.plate_thickness, "impact plate thickness");
  app.add_option("--segments", p.segments, "segments of circles around the axis")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  std::string command = "crush-mesh";
  for (int i = 1; i < argc; ++i) command += std::string(" ") + argv[i];
  try {
    crush::validate(p);
    const crush::TesterLayout l = crush::layout(p);
    struct File {
      const char *name;
      std::vector<crush::MeshPart> parts;
    };
    const std::vector<File> files = {{"rotor_pipes", crush::rotor_pipes(p)}, {"rotor_body", crush::rotor_body(p)},
                                     {"chamber", crush::chamber(p)},         {"feed_tube", crush::feed_tube(p)},
                                     {"impact_plate", crush::impact_plate(p)}};
    for (const File &file : files) {
      const crush::TriangleMesh mesh = crush::merge(file.parts);
      const std::string path = out_dir + "/" + file.name + ".stl";
      crush::write_stl(path, mesh, file.name);
      std::cout << std::left << std::setw(30) << path << std::right << std::setw(6) << mesh.size() << " triangles, "
                << file.parts.size() << " closed parts, smallest angle " << std::setprecision(3)
                << crush::smallest_angle(mesh) * 180 / std::acos(-1.0) << " deg\n";
    }
    write_layout(out_dir + "/tester.in", p, command);
    std::cout << std::setprecision(6) << "rim R = " << l.rim_radius << " m, pipe entry r0 = " << l.entry_radius
              << " m, involute base circle " << l.base_radius << " m, anvil faces from r = " << l.anvil_tip_radius
              << " to " << l.anvil_root_radius << " m\n";
  } catch (const std::exception &e) {
    std::cerr << "crush-mesh: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
