// The timestep that follows the contacts (fix crush/contact dt_action follow, docs/model.md §2.5).
//
// Every body that is in contact, or could touch something within the next `lookahead` steps, needs
// dt ≤ fraction·t_c of its own critical time t_c = 2·√(m/K_nu) (against a rigid partner on the
// unloading branch). A body in free flight needs only that it cannot reach a contact within those
// steps and that it moves less than `travel` of its radius per step. The step is the smallest
// such bound over the atoms, never above the deck's timestep.
//
// How near a free atom may be to a partner, from what LIGGGHTS already keeps:
//   - pair partners in the neighbour list: the gap and the closing speed now (every step);
//   - mesh elements in a mesh's neighbour list: the gap now, closing at most at the atom's speed
//     plus the element's fastest node (the pairs of atom and element are taken at each build);
//   - anything else: no closer than skin/2 minus the atom's displacement since the last build
//     (pairs are listed within the full skin, static meshes within skin/2, moving meshes within
//     the full skin and rebuilt before a node moves skin/2), closing at most at the atom's speed
//     plus the fastest atom or mesh node (mesh speeds taken at each build).
// When that last bound would set the step, a neighbour build is asked for the next step instead.
#ifndef CRUSH_LIGGGHTS_CONTACT_FOLLOWING_STEP_H
#define CRUSH_LIGGGHTS_CONTACT_FOLLOWING_STEP_H

#include <algorithm>
#include <limits>
#include <vector>

#include "pointers.h"

namespace LAMMPS_NS {
class FixMeshSurface;
template <typename T, int NUM_VEC, int LEN_VEC>
class MultiVectorContainer;
}

namespace crush::glue {

// Per atom type: Young's modulus and the smallest restitution against any type, with the global
// stiffness softening: what the critical time of a body needs (docs/model.md §2.5).
struct CriticalTimeTable {
  std::vector<double> youngs;         // by type - 1
  std::vector<double> e_min;          // by type - 1
  double softening = 1.0;
  bool found = false;                 // false: not a hysteretic/linear deck

  static CriticalTimeTable read(LAMMPS_NS::LAMMPS *lmp, const char *caller);
  // t_c = 2·√(m/K_nu), K_nu = E·L·softening / e_min², for a body of mass m and size L.
  double critical_time(double mass, double size, int type) const;
};

class ContactFollowingStep {
 public:
  struct Settings {
    double fraction = 0.1;   // dt / t_c of the bodies in or near contact
    double travel = 0.1;     // largest displacement per step / sphere radius
    double lookahead = 2.0;  // steps a free atom must stay clear of any partner
  };

  ContactFollowingStep(LAMMPS_NS::LAMMPS *lmp, Settings settings)
      : lmp_(lmp), settings_(settings) {}

  // Checks the walls (mesh walls only) and reads the critical-time table; call from init().
  void init(const char *caller);
  // After a neighbour build (pre_force): the reference positions; the owned atoms listed near
  // each mesh element are read at the next next_step.
  void neighbours_built();
  // The step for the next step, ≤ ceiling: `in_contact[i]` for the owned atoms in contact in this
  // step's force pass. Sets `rebuild` when the atoms' displacement bound would have set it.
  double next_step(double ceiling, const std::vector<char> &in_contact, bool &rebuild);

  const CriticalTimeTable &table() const { return table_; }

 private:
  struct NearElement {
    int mesh = 0, element = 0, atom = 0;
  };
  // The listed elements of one owned atom (near_[first, first + count), sorted by atom), and what
  // their last exact gaps said: all above `floor` with the atom at x_ref (floor -inf: not taken
  // since the build). An atom listed near a moving mesh is always taken exactly.
  struct AtomElements {
    int first = 0, count = 0;
    bool near_moving = false;
    double floor = -std::numeric_limits<double>::infinity();
    double x_ref[3] = {0.0, 0.0, 0.0};
  };
  static constexpr double kNoContact = std::numeric_limits<double>::infinity();
  // Per owned atom: in contact (or overlapping a listed partner), and the shortest time to a
  // contact at the closing speeds now.
  struct Approach {
    std::vector<char> touching;
    std::vector<double> time_to_contact;
    explicit Approach(int n) : touching(n, 0), time_to_contact(n, kNoContact) {}
    void touch(int i) {
      if (i < static_cast<int>(touching.size())) touching[i] = 1;
    }
    void closer(int i, double time) {
      if (i < static_cast<int>(time_to_contact.size()))
        time_to_contact[i] = std::min(time_to_contact[i], time);
    }
  };
  void approach_of_pairs(Approach &approach) const;
  void approach_of_meshes(Approach &approach, const std::vector<double> &speed,
                          const std::vector<double> &horizon);
  double contact_step(int i);
  void gather_meshes();
  void read_mesh_lists();
  double fastest_mesh_node() const;

  LAMMPS_NS::LAMMPS *lmp_;
  Settings settings_;
  CriticalTimeTable table_;
  std::vector<LAMMPS_NS::FixMeshSurface *> meshes_;
  std::vector<double> x_built_;        // per owned atom, 3 each: position at the last build
  std::vector<NearElement> near_;      // owned atoms in the meshes' neighbour lists, by atom
  std::vector<AtomElements> atom_elements_;  // per owned atom
  std::vector<NearElement> static_elements_;  // the listed elements of static meshes, once each
  std::vector<char> moving_;           // per mesh: its nodes may move between builds
  std::vector<LAMMPS_NS::MultiVectorContainer<double, 3, 3> *> velocities_;  // per mesh: node velocities, if any
  std::vector<double> gap_pad_;        // per mesh: what the gap may lose to the mesh's tolerances
  // Per owned atom: fraction·t_c and the mass, density, radius and type it was taken for.
  struct StepOf {
    double step = 0.0, mass = -1.0, density = 0.0, radius = 0.0;
    int type = 0;
  };
  std::vector<StepOf> contact_steps_;
  double fastest_mesh_ = 0.0;          // fastest mesh node at the last build, m/s
  bool lists_read_ = false;            // near_ and fastest_mesh_ are of the last build
};

}  // namespace crush::glue

#endif
