// fix crush/rotor: turns a rotor mesh about a fixed axis at a constant or variable speed, cheaply,
// while the wall velocity the contacts see stays exact every step.
//
//   fix ID group crush/rotor mesh MESHID origin X Y Z axis AX AY AZ omega W|v_NAME
//       [every K | lag F] [pause yes|no] [margin M] [axisymmetric yes|no]
//
// omega: rad/s, a number or an equal-style variable evaluated every step (a speed ramp). The mesh's
// per-node velocity "v" is omega x r every step. The nodes (and every per-element container of the
// mesh, the expensive part of LIGGGHTS's move/mesh) turn only in jumps (crush::RotorSchedule):
//   every K  a jump every K steps, centred on the true angle: error <= (K-1)/2·|omega|·dt;
//            every 1 is the plain every-step rotation of move/mesh ... rotate;
//   lag F    a jump whenever a node would be more than D = F·min(smallest sphere radius, skin/2)
//            from its true place (smallest radius of the group's atoms, taken again at every
//            reneighbour); the error stays within ±D. The default is lag 0: the exact rotation every
//            step while a body can reach the mesh. Any lag changes the contacts of a body pressed on
//            a pipe wall (the wall stands still along its normal between jumps, so the contact
//            becomes a train of small impacts): tests/scenes/rotor measured exit speeds 3-14 % off
//            already with every 2 or lag 0.01; use them only to explore.
// pause yes (default): while no atom of the group can come within its radius + margin of the mesh
// at any angle, the mesh does not move at all; it catches up by the whole accumulated angle the first
// step one can. "Can come" is judged in the meridian half-plane (distance from the axis, position
// along it) against the swept profile of the mesh's triangles (crush::SweptProfile, conservative):
// a body resting near the axis above the hub, inside the pipes' inner ends, holds the mesh too.
// margin: m, default the neighbour skin.
// A jump that takes the mesh more than skin/2 from where it was at the last neighbour build
// rebuilds the neighbour lists in that same step (move/mesh does it one step late).
// axisymmetric yes: the nodes never move, only the wall velocity turns (a rotor body of revolution
// under a speed ramp; at constant speed fix mesh/surface surface_ang_vel does the same).
// Global vector f_ID[1..7]: true angle (rad), mesh angle (rad), lag now (m at the reach), largest
// lag so far (m), jumps, steps held, neighbour rebuilds forced.
//
// The fix must be the only mover of its mesh. It is not a move/mesh style (LIGGGHTS casts fixes
// found by the prefix move/mesh to FixMoveMesh), so unfix it before the mesh it turns.
#ifndef CRUSH_LIGGGHTS_FIX_CRUSH_ROTOR_H
#define CRUSH_LIGGGHTS_FIX_CRUSH_ROTOR_H

#include <memory>
#include <string>
#include <vector>

#include "fix.h"

#include "model/rotor_schedule.h"
#include "model/swept_profile.h"

namespace LAMMPS_NS {

template <typename T, int NUM_VEC, int LEN_VEC>
class MultiVectorContainer;

class FixCrushRotor : public Fix {
 public:
  FixCrushRotor(LAMMPS *lmp, int narg, char **arg);
  ~FixCrushRotor() override;
  int setmask() override;
  void post_create() override;
  void pre_delete(bool unfixflag) override;
  void init() override;
  void setup(int vflag) override;
  void initial_integrate(int vflag) override;
  void pre_neighbor() override;
  double compute_vector(int n) override;

 private:
  void read_arguments(const std::vector<std::string> &words);
  void attach_mesh();
  class FixMesh *find_mesh() const;
  class TriMesh *tri_mesh() const;
  void measure_mesh();
  void measure_profile(class TriMesh *mesh);
  double smallest_radius() const;
  bool body_can_reach() const;
  double current_omega();
  void find_wall_velocity();
  void set_wall_velocity(double omega);
  void update_allowed_lag();

  std::string mesh_id_;
  class FixMesh *fix_mesh_ = nullptr;
  class TriMesh *triangles_ = nullptr;  // fix_mesh_'s mesh and its node velocities "v", found at
  MultiVectorContainer<double, 3, 3> *node_velocity_ = nullptr;  // setup (each run)
  double origin_[3] = {0.0, 0.0, 0.0};
  double axis_[3] = {0.0, 0.0, 1.0};
  double omega_ = 0.0;
  std::string omega_variable_;   // empty: constant omega_
  int omega_ivar_ = -1;
  int every_ = 0;                // 0: the lag rule
  double lag_fraction_ = 0.0;
  bool pause_ = true;
  double margin_ = -1.0;         // < 0: the neighbour skin
  bool axisymmetric_ = false;
  bool registered_ = false;

  std::unique_ptr<crush::RotorSchedule> schedule_;
  std::unique_ptr<crush::SweptProfile> profile_;  // where the turning mesh can be, in (rho, z)
  double axial_lo_ = 0.0, axial_hi_ = 0.0;  // extent of the mesh along the axis (from origin)
  double angle_at_build_ = 0.0;  // mesh angle at the last neighbour build
  double velocity_omega_ = 0.0;  // omega of the wall velocity now set
  bool velocity_valid_ = false;
  double largest_lag_ = 0.0;
  double jumps_ = 0.0, held_steps_ = 0.0, forced_builds_ = 0.0;
};

}  // namespace LAMMPS_NS

#endif
