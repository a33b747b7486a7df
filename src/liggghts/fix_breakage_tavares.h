// fix breakage/tavares: Tavares breakage with cumulative damage (docs/model.md §3), the LIGGGHTS
// side. The breakage state and every decision live in crush::tavares::Population
// (src/model/population.h); this fix feeds it each step with the bodies' contact energies and
// poses (gathered over the ranks) and carries out its plans in LIGGGHTS: it removes broken bodies,
// creates their fragments as multisphere clumps, writes the outputs and the restart record.
// Full syntax: docs/styles/fix_breakage_tavares.md.
//
//   fix ID group breakage/tavares keyword value ...
//     material:  e_inf d0 phi sigma2 emax_ratio gamma A b_prime e_min
//     product:   t10_norm e50b|fracture, progeny linear|gaudin-schumann|beta, beta_table FILE,
//                min_size (fines below, m)
//     fragments: spheres N (per clump), single_sphere_size S (m), impact_concentration C,
//                fines_cells N, fragment_clump cover|surface
//     retirement (docs/model.md §3.9): retire_below Z (m: bodies whose centre is below z = Z and
//                moving down), retire_rest V (m/s: bodies slower than V at two checks in a row;
//                speed of the centre plus |ω|·reach), retire_every T (s between checks, default
//                0.01: for retire_rest above 2·V/g, so that the top of a bounce is not rest)
//     run:       seed N, out DIR, ledger_every N (steps; 0: end of each run only),
//                clock_offset T (s: the clock of events and ledger starts at T, the deck's time
//                before the simulation),
//                breakage yes|no (no: energies and damage only), label KEY VALUE (ledger header;
//                a VALUE v_NAME is the equal-style variable NAME, evaluated when the ledger is written)
//
// It tracks the multisphere bodies it creates itself (fed by the crush/feed command, and every
// fragment) and the plain sphere atoms of its group (fed by the deck's own insertion; each is
// given the polyhedron inscribed in it, with the sphere's mass and its diameter as size).
// Per atom (f_ID[1..5], for dumps): id, generation, size (m), current fracture energy E_n (J/kg)
// and damage 1 − E_n/E_0 of the body the sphere belongs to (0 for atoms the fix does not track).
// Bodies with an atom outside the box at a neighbour build are taken out as lost (ledger kind
// lost), before LIGGGHTS drops their atoms.
// Global vector: 1 bodies (simulated, retired and lost), 2 breakage events, 3 damage events, 4 fines mass (kg),
// 5 mass of bodies and fines (kg, constant), 6 largest relative change of linear momentum and
// 7 largest relative gain of kinetic energy over the replacements so far (fragments + fines vs
// parent, as LIGGGHTS has them at the instant of replacement; ≤ 0 when no energy is injected),
// 8 kinetic energy that left the simulation so far (J): with the fines (the parents' minus their
// fragments', at each replacement; docs/model.md §8) and with the retired and lost bodies (theirs
// when taken out); 9 the first moment Σ m·z of that mass where it left (kg·m: its potential
// energy is g·moment under gravity g along −z), 10 Σ m·z of the simulated bodies (kg·m;
// multisphere bodies at their centre of mass with their own mass: thermo's per-sphere mass of a
// clump sphere is its body's, so a sum over the spheres counts a body once per sphere),
// 11 simulated bodies, 12 retired bodies, 13 lost bodies, 14 wall seconds this fix spent in its
// steps (gathering contacts and poses, breakage, replacement, retirement; the slowest rank's).
#ifndef CRUSH_LIGGGHTS_FIX_BREAKAGE_TAVARES_H
#define CRUSH_LIGGGHTS_FIX_BREAKAGE_TAVARES_H

#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "fix.h"

#include "model/population.h"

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
  void pre_force(int vflag) override;
  void end_of_step() override;
  void grow_arrays(int nmax) override;
  double memory_usage() override;
  void post_run() override;
  double compute_vector(int n) override;
  double mass_moment_z();
  // The whole state (the population, the clock, the atom types) travels in the restart file;
  // redefine the fix with the same ID after read_restart and do not feed again.
  void write_restart(FILE *fp) override;
  void restart(char *buf) override;
  // Ghost atoms must reach across a whole body, or a body spanning two ranks loses atoms.
  double extend_cut_ghost() override { return 2.0 * population_.largest_bound(); }
  // Largest sphere of the bodies it creates: LIGGGHTS sizes the pair cutoff before they exist.
  double max_rad(int) override { return population_.largest_sphere(); }
  // Atom types of the bodies this fix creates (LIGGGHTS checks them before any atom exists).
  int min_type() override { return min_type_; }
  int max_type() override { return max_type_; }

  // A particle to create at the next exchange (crush/feed): shape in its STL frame, pose of that
  // frame in space.
  struct Feed {
    crush::ConvexPolyhedron shape;
    double density = 0.0;
    int spheres = 8;
    crush::ClumpMethod clump = crush::ClumpMethod::cover;
    int atom_type = 1;
    crush::Pose pose;
  };
  long long add_feed(const Feed &feed);  // returns the body's id
  const crush::tavares::Population &population() const { return population_; }

 private:
  // Where a tracked body is, how it moves, which rank owns it (holds the multisphere body or, for
  // a plain sphere, the atom) and its atom type.
  struct OwnedBody {
    crush::Pose pose;
    crush::tavares::Motion motion;
    int rank = -1;
    int type = 1;
  };

  void parse(int narg, char **arg);
  std::map<long long, crush::tavares::BodyContact> gather_contacts();
  void gather_held_contacts(const std::vector<long long> &ids,
                            std::map<long long, crush::tavares::BodyContact> &contacts);
  void note_onsets(const std::vector<long long> &ids,
                   const std::map<long long, crush::tavares::BodyContact> &contacts);
  std::map<long long, OwnedBody> gather_bodies(const std::vector<long long> &ids);
  void adopt_plain_spheres();
  void break_bodies(const std::vector<long long> &ids,
                    const std::map<long long, crush::tavares::BodyContact> &contacts);
  void replace_bodies();
  std::map<long long, std::vector<crush::Plane>> walls_near(const std::map<long long, OwnedBody> &owners);
  std::map<long long, std::vector<crush::Sphere>> neighbours_near(const std::map<long long, OwnedBody> &owners);
  void report_handed_over(int local);
  std::vector<long long> bodies_outside_box();
  void take_out(const std::vector<long long> &ids, crush::tavares::Fate fate);
  void choose_retirements();
  void remove_atoms_of(const std::vector<long long> &ids);
  std::map<long long, crush::tavares::Motion> motion_by_parent(
      const std::map<long long, long long> &parent_of_new);
  void refresh_tag_map();
  void fill_per_atom();
  void write_outputs();
  [[noreturn]] void fail(const std::string &message);

  crush::tavares::Population population_;
  std::string out_dir_ = ".";
  long long ledger_every_ = 0;
  bool breakage_ = true;
  std::vector<std::pair<std::string, std::string>> labels_;
  int min_type_ = 0, max_type_ = 0;
  double clock_ = 0.0;  // simulated time since the fix was defined (restarts included), s
  crush::tavares::RetirementRules retirement_;
  double retire_every_ = 0.01;       // s between retirement checks
  double next_retire_check_ = 0.0;   // clock of the next check
  std::vector<long long> retiring_;  // chosen at the last check, taken out at the next build
  double busy_seconds_ = 0.0;       // wall time in end_of_step and pre_exchange, this rank

  class FixPropertyAtom *body_id_ = nullptr;  // per-atom id of the tracked body (0: none)
  class FixPropertyAtom *birth_step_ = nullptr;  // per-atom step a fragment sphere was born (-1: none)
  long long born_at_ = -1;  // last step fragments were created
  class FixCrushContact *contact_ = nullptr;
  class FixMultisphere *multisphere_ = nullptr;
  static constexpr int kPerAtom = 5;
  double **per_atom_ = nullptr;  // id, generation, size, fracture energy, damage of each atom's body
  std::map<int, long long> id_of_tag_;    // multisphere body tag -> body id
};

}  // namespace LAMMPS_NS

#endif
