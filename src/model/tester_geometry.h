// Geometry of the rotary impact tester of docs/model.md §6.1 (rotor, crushing chamber, feed tube)
// and of the impact plate of §6.2, built as closed triangle meshes in metres.
//
// Frame: z is the rotor axis, pointing up; z = 0 is the floor of the rotor's central chamber (the
// bottom of the pipe bores). The rotor turns counter-clockwise seen from above (omega > 0 about +z).
//
// Rotor, split by how a deck moves it:
//   pipes (moving, non-axisymmetric): four thick-walled radial pipes from the entry radius r0 to
//     the rim R, a square hub plate under the central chamber and four dividers (vertical wedges
//     between the pipe mouths) that steer a particle sliding off the cone into a pipe;
//   body (axisymmetric, may stay static with surface_ang_vel): bottom disc, dividing cone on the hub
//     plate, top plate with the feed inlet.
// Chamber (static): ring of anvils whose impact faces are involutes of the circle that all exit
//   trajectories touch (so a particle leaving the rim hits a face perpendicularly), with the
//   outer wall as the back of the ring, floor and lid; feed tube through the lid.
#ifndef CRUSH_MODEL_TESTER_GEOMETRY_H
#define CRUSH_MODEL_TESTER_GEOMETRY_H

#include "model/stl.h"

#include <string>
#include <vector>

namespace crush {

// Parameters with the docs/model.md §6.1 defaults (lengths in metres, angles in degrees).
struct TesterParameters {
  // rotor
  double rotor_diameter = 0.400;   // 400 mm
  double rotor_height = 0.080;     // 80 mm, bottom of the disc to top of the top plate
  double inlet_diameter = 0.050;   // feed inlet 50 mm
  double cone_height = 0.010;      // dividing cone 10 mm high
  double pipe_diameter = 0.050;    // 50 mm, diameter of the circle inscribed in the bore
  int pipe_count = 4;              // four pipes
  int pipe_sides = 8;              // bore polygon (multiple of 4: flat floor, flat side walls)
  double pipe_wall = 0.005;        // pipe wall thickness
  double disc_thickness = 0.010;   // rotor bottom disc
  double entry_clearance = 0.001;  // r0 = pipe outer half-width + this
  // chamber
  int anvil_count = 12;               // 12 anvils
  double anvil_diameter = 1.200;      // 1200 mm, circle through the anvil tips
  double spread_angle = 30.0;         // 30 deg, angular pitch of one anvil's tooth profile
  double back_angle = 3.0;            // part of the pitch taken by the back of the tooth
  int face_segments = 6;              // straight pieces approximating one involute face
  double base_radius = 0.0;           // involute base circle; 0: R^2 / sqrt(2 R^2 - r0^2)
  double chamber_diameter = 1.500;    // outer wall
  double chamber_floor = -0.150;      // z of the top of the floor
  double chamber_lid = 0.150;         // z of the bottom of the lid
  double slab_thickness = 0.010;      // floor and lid
  // feed tube (vertical, on the axis, through the lid)
  double feed_inner_diameter = 0.040;
  double feed_wall = 0.003;
  double feed_bottom = 0.075;
  double feed_top = 0.300;
  // impact plate (docs/model.md §6.2): square steel plate, top face at z = 0
  double plate_size = 0.200;
  double plate_thickness = 0.010;
  // tessellation of circles around the axis
  int segments = 48;
};

// Derived dimensions (all from TesterParameters; see tester_geometry.cpp for the layout).
struct TesterLayout {
  double rim_radius;         // R
  double entry_radius;       // r0, where the pipe bores start
  double bore_radius;        // inscribed radius of the bore
  double pipe_axis_z;        // height of the pipe axes
  double disc_bottom_z, disc_top_z;
  double top_plate_bottom_z, top_plate_top_z;
  double base_radius;        // involute base circle
  double anvil_tip_radius;   // inner ends of the impact faces
  double anvil_root_radius;  // outer ends of the impact faces
};

// A named closed part; several parts make up one STL file.
struct MeshPart {
  std::string name;
  TriangleMesh mesh;
};

// Throws std::runtime_error naming the parameter, its value and what is allowed.
void validate(const TesterParameters &p);
TesterLayout layout(const TesterParameters &p);

std::vector<MeshPart> rotor_pipes(const TesterParameters &p);  // pipes, hub plate, dividers
std::vector<MeshPart> rotor_body(const TesterParameters &p);   // disc, cone, top plate
std::vector<MeshPart> chamber(const TesterParameters &p);      // anvil ring, floor, lid
std::vector<MeshPart> feed_tube(const TesterParameters &p);
std::vector<MeshPart> impact_plate(const TesterParameters &p);

// The inner outline of the anvil ring in the xy plane, counter-clockwise: per anvil the involute
// face from root to tip, then the back of the tooth to the next root.
std::vector<Eigen::Vector2d> anvil_outline(const TesterParameters &p);

TriangleMesh merge(const std::vector<MeshPart> &parts);

// Mesh checks shared by the tool and the tests.
// Every edge is used by exactly two triangles, once in each direction (closed and consistently
// oriented). Vertices must match exactly, as they do in the generated meshes.
bool is_closed(const TriangleMesh &mesh);
double signed_volume(const TriangleMesh &mesh);  // > 0 for a closed mesh with outward normals
double smallest_angle(const TriangleMesh &mesh); // radians, over all corners of all triangles

}  // namespace crush

#endif
