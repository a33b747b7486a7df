// fix crush/checkpoint: what an interrupted run leaves behind, and how a restarted one goes on.
//
//   fix ID all crush/checkpoint restart FILE [ledger FILE] [tend T] [keep NAME]... [deck NAME]
//       [fixed NAME]... [resume yes|no] [clock_offset T] [progress_wall S]
//
// It also says what the run costs: the steps to tend at its first step (a warning above 1e8), the
// measured rate and wall time after 5 s, and a progress line at least every progress_wall seconds
// of wall time (default 30; tend on the deck's clock, LIGGGHTS's time + clock_offset).
// The record also carries the run's identity: the deck's name, tend and the values of the `fixed`
// variables (those that cannot change on a resume). Defined again after read_restart, the fix
// refuses a record of another deck, other fixed values or a tend not after the restart's time,
// listing every difference; with `resume yes` a restart file without its record is refused too.
//
// When SIGTERM or SIGINT stops the run (liggghts-crush stops at the end of the current step, see
// src/liggghts/interruption.h), liggghts-crush writes the restart file FILE, adds
// `interrupted=SIGTERM tend=T` to the header of the ledger FILE (docs/model.md §9.1) and exits with
// 128 + the signal number. A run that ends with an error instead gets `failed=error` in that
// ledger's header (src/liggghts/interruption.h). Under MPI the ranks agree every 20 steps whether one got a signal, so all
// stop at the same step (src/liggghts/interruption.h). The fix's own restart record carries the simulated time and the values of
// the equal-style variables named by `keep` (numbers the deck computed once, e.g. the mechanical
// energy at the start); the same fix defined after read_restart sets LIGGGHTS's clock (thermo
// keyword time, which read_restart alone restarts from step × dt), the timestep the run had (a
// deck must then not issue `timestep` again) and those variables again.
#ifndef CRUSH_LIGGGHTS_FIX_CRUSH_CHECKPOINT_H
#define CRUSH_LIGGGHTS_FIX_CRUSH_CHECKPOINT_H

#include <string>
#include <vector>

#include "fix.h"

#include "liggghts/interruption.h"

namespace LAMMPS_NS {

class FixCrushCheckpoint : public Fix, public crush::glue::Checkpoint {
 public:
  FixCrushCheckpoint(LAMMPS *lmp, int narg, char **arg);
  ~FixCrushCheckpoint() override;
  int setmask() override;
  void init() override;
  void end_of_step() override;
  void write_restart(FILE *fp) override;
  void restart(char *buf) override;

  std::string checkpoint_id() const override { return id; }
  const std::string &restart_file() const override { return restart_file_; }
  const std::string &ledger_file() const override { return ledger_file_; }
  const std::string &tend() const override { return tend_; }

 private:
  std::string restart_file_, ledger_file_;
  std::string tend_;
  std::vector<std::string> kept_;
  std::string deck_;                 // the deck's name, recorded and compared on a resume
  std::vector<std::string> fixed_;   // variables that cannot change on a resume
  bool resume_ = false;              // this run resumes: the restart file must hold this fix's record
  bool restored_ = false;            // restart() found it
  double clock_offset_ = 0.0;        // the deck's clock minus LIGGGHTS's time (s)
  double progress_wall_ = 30.0;      // a progress line at least this often (s of wall time)
  double wall_start_ = -1.0, last_report_ = 0.0;
  long long step_start_ = 0;
  bool rate_reported_ = false;

  void report_cost();

  std::string variable_text(const std::string &name) const;
  void check_identity(const std::string &record) const;
};

}  // namespace LAMMPS_NS

#endif
