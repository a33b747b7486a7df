// fix crush/output: output at intervals of simulated time, whatever the timestep does (fix
// crush/contact dt_action adapt or follow changes it during a run).
//
//   fix ID group crush/output interval DT [offset T] [file|append FILE] [title TEXT] [row TEXT]
//       [digits N] [peak f_ID|f_ID[N]|v_NAME] [dump DUMP-ID PATTERN PVD]... [resume yes|no]
//
// At the first step at or after every t = k·DT on the clock LIGGGHTS time + T (offset, s, default 0:
// the deck's own clock, e.g. the rotary deck's fall time before the simulation):
// - row: the text, with $(...) and ${...} substituted as fix print does, is written as one line to
//   FILE (file: a new file with the title line first; append: added to FILE); with digits N
//   (1 to 17) its non-integer numbers are written with N significant digits (crush::rounded_row);
// - dump: the dump DUMP-ID writes in this step; its file (PATTERN with '*' the step, as the dump
//   was given) is added with its time to the ParaView collection PVD (relative to PVD's folder),
//   which is rewritten whole through a temporary file and a rename after every dump, so it always
//   lists exactly the files written so far. The fix takes over the dump's timing: the dump's own
//   interval is set to never (it still writes at step 0 of the first run, which PVD lists too).
//   While the simulation holds no atom (before a deck's feed is inserted) no dump writes: no
//   empty frame.
// resume yes (or 1; default no): a run read from a restart file goes on with the collections: the
// entries of an existing PVD before the current time are kept.
// peak: the largest value of the quantity (a global scalar or vector element of a fix, or an
// equal-style variable) over the steps since the last row, this step included; the fix's global
// scalar f_ID is that peak (use $(f_ID) in the row). Reset after every row.
#ifndef CRUSH_LIGGGHTS_FIX_CRUSH_OUTPUT_H
#define CRUSH_LIGGGHTS_FIX_CRUSH_OUTPUT_H

#include <cstdio>
#include <string>
#include <vector>

#include "fix.h"

#include "model/output_schedule.h"

namespace LAMMPS_NS {

class FixCrushOutput : public Fix {
 public:
  FixCrushOutput(LAMMPS *lmp, int narg, char **arg);
  ~FixCrushOutput() override;
  int setmask() override;
  void init() override;
  void setup(int vflag) override;
  void end_of_step() override;
  double compute_scalar() override;

 private:
  struct DumpOutput {
    std::string id, pattern, pvd;
    int index = -1;  // in output->dump
    std::vector<crush::CollectionEntry> entries;
  };
  void read_arguments(const std::vector<std::string> &words);
  double clock() const;
  double peak_source() const;
  void write_row();
  void dump_now(DumpOutput &d, double t);
  void write_collection(const DumpOutput &d) const;

  crush::OutputSchedule schedule_{1.0};
  double offset_ = 0.0;
  std::string file_, title_, row_;
  bool append_ = false;
  FILE *fp_ = nullptr;
  std::string peak_name_;
  int peak_fix_ = -1, peak_index_ = 0, peak_variable_ = -1;
  double peak_ = 0.0;
  bool peak_fresh_ = true;  // no step since the last row
  bool started_ = false;
  bool resume_ = false;
  int digits_ = 0;  // 0: the row as substituted
  std::vector<DumpOutput> dumps_;
  char *copy_ = nullptr, *work_ = nullptr;  // fix print's substitution buffers (LAMMPS memory)
  int max_copy_ = 0, max_work_ = 0;
};

}  // namespace LAMMPS_NS

#endif
