// The seven limestone particles of docs/model.md §4: convex polyhedra of C faces tangent to an
// ellipsoid, with the proportions H (height/length) and V (width/length) measured on the polyhedron
// itself, scaled to the binding mass; and the LIGGGHTS multisphere template file of a clump.
#ifndef CRUSH_MODEL_SHAPE_GENERATOR_H
#define CRUSH_MODEL_SHAPE_GENERATOR_H

#include "model/clump.h"
#include "model/polyhedron.h"

#include <string>
#include <vector>

namespace crush {

struct ShapeSpec {
  double H = 1.0;           // vertical height (z extent) / horizontal length (x extent)
  double V = 1.0;           // horizontal width (y extent) / horizontal length (x extent)
  int faces = 25;           // C
  double mass = 0.009;      // kg
  double density = 2700.0;  // kg/m³
};

// Row `particle` (1..7) of the docs/model.md §4 table at density 2700. Throws for another number.
ShapeSpec spec_particle(int particle);

struct GeneratedShape {
  ShapeSpec spec;
  ConvexPolyhedron polyhedron;  // centroid at the origin, metres
  double H = 0.0, V = 0.0;      // as measured on the polyhedron's x, y, z extents
  Eigen::Vector3d semi_axes;    // of the ellipsoid the faces touch (relative, length axis 1)
  int iterations = 0;
};

// Tangent planes of the ellipsoid with semi-axes (1, b, c) at the images of a Fibonacci sphere of
// C directions (point E·u, normal E⁻¹·u, E = diag(1, b, c)); each touches the ellipsoid at its own
// point, so every plane is a face and there are exactly C. b and c are iterated (b ← b·V/V_measured,
// c ← c·H/H_measured) until the polyhedron's extents give H and V within 1e-6, then the solid is
// scaled to volume mass/density. Deterministic. Throws std::runtime_error naming a bad field
// (H, V > 0, faces >= 6, mass, density > 0) or a failure to converge.
GeneratedShape generate_shape(const ShapeSpec &spec);

// Writes a `spheres file` of fix particletemplate/multisphere: a comment header, then one line
// "x y z r" per sphere (metres, the polyhedron's frame). Atomic (temporary file, then rename).
void write_multisphere(const std::string &path, const std::vector<Sphere> &spheres,
                       const std::string &comment);

}  // namespace crush

#endif
