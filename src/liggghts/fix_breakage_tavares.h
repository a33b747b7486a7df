// fix breakage/tavares: Tavares breakage with cumulative damage (SPEC §3). It tracks the
// multisphere bodies it creates itself (fed by the crush/feed command, and every fragment) and the
// plain sphere atoms of its group (fed by the deck's own insertion; each is given the polyhedron
// inscribed in it, with the sphere's mass and its diameter as size);
// each step it reads the bodies' specific contact energy from fix crush/contact, follows their
// loading cycles, weakens them after sub-critical cycles and replaces a body whose energy exceeds
// its fracture energy by Voronoi fragments of its polyhedron (clumps of spheres), writing the
// unresolved fines, the ledger, the shapes and the event log of DESIGN.md.
//
//   fix ID group breakage/tavares keyword value ...
//     material:  e_inf d0 phi sigma2 emax_ratio gamma A b_prime e_min (SPEC §3, §5 defaults)
//     product:   t10_norm e50b|fracture, progeny linear|gaudin-schumann|beta, beta_table FILE,
//                min_size (fines below, m)
//     fragments: spheres N (per clump), single_sphere_size S (m), impact_concentration C,
//                fines_cells N
//     run:       seed N, out DIR, ledger_every N (steps; 0: end of each run only),
//                breakage yes|no (no: energies and damage only), label KEY VALUE (ledger header;
//                a VALUE v_NAME is the equal-style variable NAME, evaluated when the ledger is written)
//
// Per atom (f_ID[1..3], for dumps): id, generation and size (m) of the body the sphere belongs to
// (0 for atoms the fix does not track).
// Global vector: 1 bodies, 2 breakage events, 3 damage events, 4 fines mass (kg),
// 5 mass of bodies and fines (kg, constant), 6 largest relative change of linear momentum and
// 7 largest relative gain of kinetic energy over the replacements so far (fragments + fines vs
// parent, at the instant of replacement; the gain is ≤ 0 when no energy is injected).
#ifndef CRUSH_LIGGGHTS_FIX_BREAKAGE_TAVARES_H
#define CRUSH_LIGGGHTS_FIX_BREAKAGE_TAVARES_H

#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "fix.h"

#include "liggghts/body_builder.h"
#include "model/breakage.h"
#include "model/loading_cycle.h"
#include "model/ledger.h"

namespace LAMMPS_NS {

class FixBreakageTavares : public Fix {
 public:
  FixBreakageTavares(LAMMPS *lmp, int narg, char **arg);
  ~FixBreakageTavares() override;
  void post_create() override;
  int setmask() override;
  void init() override;
  void setup(int vflag) override;
  void setup_pre_exchange() override;
  void pre_exchange() override;
  void end_of_step() override;
  void grow_arrays(int nmax) override;
  double memory_usage() override;
  void post_run() override;
  double compute_vector(int n) override;
  // The whole state of the fix (bodies, fines, events, pending replacements) travels in the
  // restart file; redefine the fix with the same ID after read_restart and do not feed again.
  void write_restart(FILE *fp) override;
  void restart(char *buf) override;
  // Atom types of the bodies this fix creates (LIGGGHTS checks them before any atom exists).
  // Ghost atoms must reach across a whole body, or a body spanning two ranks loses atoms.
  double extend_cut_ghost() override { return 2.0 * max_bound_; }
  // Largest sphere of the bodies it creates: LIGGGHTS sizes the pair cutoff before they exist.
  double max_rad(int) override { return max_sphere_radius_; }
  int min_type() override { return min_type_; }
  int max_type() override { return max_type_; }

  // A particle to create at the next exchange (crush/feed): shape in its STL frame, pose of that
  // frame in space.
  struct Feed {
    crush::ConvexPolyhedron shape;
    double density = 0.0;
    int spheres = 8;
    int atom_type = 1;
    crush::glue::BodyPose pose;
  };
  void add_feed(const Feed &feed);

 private:
  struct BodyState {
    long long parent = 0;
    int generation = 0;
    double fracture_energy = 0.0;  // current E_{n}, J/kg
    double mass = 0.0;
    crush::ConvexPolyhedron shape;  // body frame = LIGGGHTS principal frame, centroid at origin
    std::vector<crush::Sphere> clump;  // its spheres, body frame
    double size = 0.0;              // volume-equivalent diameter, m
    bool plain_sphere = false;      // a sphere atom of the deck, not a multisphere body
    crush::tavares::LoadingCycle cycle;
    bool newborn = true;            // created at birth_step, its first end of step still to come
    double birth_step = -1.0;
    double sieve = -1.0;            // sieve size, computed once when first written (m)
    Eigen::Vector3d dimensions = Eigen::Vector3d::Zero();  // a >= b >= c, with the sieve size
  };
  // A body to create at the next exchange, placed relative to its parent (or, for a feed, in space).
  struct Pending {
    long long id = 0;
    long long parent = 0;  // 0 for a feed
    crush::glue::BodySpec spec;  // pose relative to the parent frame for fragments
    crush::glue::BodyPose in_space;  // where it would be now, for outputs written before creation
  };
  struct ContactRecord {
    double energy = 0.0, force = 0.0;
    double x[3] = {0.0, 0.0, 0.0};
  };

  void parse(int narg, char **arg);
  std::vector<double> pack_state() const;
  void unpack_state(const double *data, size_t size);
  // size: the body's size L (m); 0 takes the volume-equivalent diameter of the shape.
  long long register_body(long long parent, int generation, const crush::ConvexPolyhedron &shape,
                          double mass, const std::vector<crush::Sphere> &clump, double size = 0.0);
  std::map<long long, ContactRecord> gather_contacts();
  // Where a tracked body is, which rank owns it (holds the multisphere body or, for a plain
  // sphere, the atom) and its atom type.
  struct OwnedPose {
    crush::glue::BodyPose pose;
    int rank = -1;
    int type = 1;
  };
  std::map<long long, OwnedPose> gather_poses(const std::vector<long long> &ids);
  void register_plain_spheres();
  void break_body(long long id, double energy, const double *impact_space,
                  const crush::glue::BodyPose &pose, int atom_type_of_parent);
  void damage_body(long long id, BodyState &body);
  crush::BreakageEvent new_event(crush::EventKind kind, long long id, const BodyState &body,
                                 double e_c) const;
  void replace_bodies();
  void refresh_tag_map();
  void write_outputs();
  double current_time() const;
  [[noreturn]] void fail(const std::string &message);

  crush::tavares::Parameters parameters_;
  crush::tavares::FragmentOptions fragment_options_;
  long long seed_ = 1;
  std::string out_dir_ = ".";
  long long ledger_every_ = 0;
  bool breakage_ = true;
  std::vector<std::pair<std::string, std::string>> labels_;

  class FixPropertyAtom *body_id_ = nullptr;  // per-atom id of the tracked body (0: none)
  class FixCrushContact *contact_ = nullptr;
  class FixMultisphere *multisphere_ = nullptr;

  void fill_per_atom();
  double **per_atom_ = nullptr;            // id, generation, size of each atom's body
  std::map<long long, BodyState> bodies_;  // replicated on every rank
  std::map<int, long long> id_of_tag_;     // multisphere body tag -> body id
  std::vector<Pending> pending_;
  std::vector<long long> doomed_;  // bodies to remove at the next exchange
  std::vector<crush::LedgerRow> fines_;
  // Fines of parents broken this step, placed at the parent's pose when it is replaced.
  struct PendingFines {
    long long parent;
    Eigen::Vector3d offset;  // centroid of the piece's cells, parent frame
    size_t row;              // its row in fines_
  };
  std::vector<PendingFines> pending_fines_;
  std::map<long long, double> parent_mass_;            // parents replaced at the next exchange
  std::map<long long, Eigen::Matrix3d> parent_inertia_;  // their inertia, body frame
  double momentum_error_ = 0.0;  // largest relative momentum change of a replacement
  double energy_gain_ = 0.0;     // largest relative kinetic energy gain of a replacement
  std::vector<crush::BreakageEvent> events_;
  long long next_id_ = 1;
  double feed_mass_ = 0.0, feed_size_ = 0.0;
  int breakage_events_ = 0, damage_events_ = 0;
  int min_type_ = 0, max_type_ = 0;
  double max_bound_ = 0.0;
  double max_sphere_radius_ = 0.0;
  double clock_ = 0.0;  // simulated time since the fix was defined (restarts included), s  // largest distance of a vertex from its body's centre, m
};

}  // namespace LAMMPS_NS

#endif
