// Command crush/run_scope: lets a driver deck run one scene deck after another in one process (a
// LIGGGHTS partition of scripts/sweep --mode partitions) as if each ran in a fresh process.
//
//   crush/run_scope mark      remember the variables defined now (the driver's own, -var ones)
//   crush/run_scope restore   delete every variable defined since mark, and reseed random()
//
// `clear` keeps every variable, so without it an index variable of one run (`variable x index`
// ignores a second definition) or one advanced by `next` would leak into the next run, and the
// generator of random() in equal-style variables, seeded once per process, would go on from the
// previous run's draws. Use: mark once before the loop, restore after each `clear`.
//
//   crush/screen FILE         the screen output of this world (partition) goes to FILE from now on
//                             (line by line; LIGGGHTS has `log FILE` for the log but nothing for
//                             the screen); the previous screen file is closed, stdout is left open
#ifndef CRUSH_LIGGGHTS_COMMAND_CRUSH_RUN_SCOPE_H
#define CRUSH_LIGGGHTS_COMMAND_CRUSH_RUN_SCOPE_H

namespace LAMMPS_NS {
class LAMMPS;
}

namespace crush::glue {

void crush_run_scope_command(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg);
void crush_screen_command(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg);

}  // namespace crush::glue

#endif
