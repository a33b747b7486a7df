// Registration of the project's styles (the tables below) into LIGGGHTS's style maps, through
// src/liggghts/private_access.h.
//
// `clear` destroys Modify and Force and builds new ones with only the built-in styles. Input::clear()
// then calls LAMMPS::post_create() through the PLT of libliggghts.so, so the definition of
// post_create() in this executable (which exports its symbols) interposes on the library's: it runs
// the library's own post_create() and registers our styles again. The LAMMPS constructor calls it
// too; main() registers explicitly as well, so nothing depends on how the library binds that call.
// After `clear` it also forgets the particles crush/feed queued for the fixes that are gone.

#include "liggghts/style_registry.h"

#include <dlfcn.h>

#include "lammps.h"

#include "liggghts/command_crush_check.h"
#include "liggghts/command_crush_run_scope.h"
#include "liggghts/command_crush_feed.h"
#include "liggghts/command_crush_stl.h"
#include "liggghts/contact_styles.h"
#include "liggghts/fix_breakage_tavares.h"
#include "liggghts/fix_crush_checkpoint.h"
#include "liggghts/fix_crush_contact.h"
#include "liggghts/fix_crush_output.h"
#include "liggghts/fix_crush_rotor.h"
#include "liggghts/fix_crush_stream.h"
#include "liggghts/private_access.h"

namespace crush::glue {
namespace {

struct FixStyle {
  const char *name;
  FixCreator create;
  const char *summary;
};

const FixStyle kFixes[] = {
    {"breakage/tavares", &create_fix<LAMMPS_NS::FixBreakageTavares>,
     "Tavares breakage with cumulative damage; fragments as Voronoi-cell clumps"},
    {"crush/checkpoint", &create_fix<LAMMPS_NS::FixCrushCheckpoint>,
     "on SIGTERM/SIGINT: restart file and ledger marked interrupted; clock and kept variables across restarts"},
    {"crush/contact", &create_fix<LAMMPS_NS::FixCrushContact>,
     "per-sphere contact energy and largest normal force; contact timestep check"},
    {"crush/output", &create_fix<LAMMPS_NS::FixCrushOutput>,
     "rows and dumps at intervals of simulated time whatever the timestep; peak since the last row; .pvd collections"},
    {"crush/rotor", &create_fix<LAMMPS_NS::FixCrushRotor>,
     "turns a rotor mesh in jumps within a lag bound, exact wall velocity every step; holds while no body is near"},
    {"crush/stream", &create_fix<LAMMPS_NS::FixCrushStream>,
     "feeds breakable polyhedra at a mass rate (kg/s or t/h) from a mix of shapes and sizes; feed and stream series files"},
};

struct CommandStyle {
  const char *name;
  CommandCreator run;
  const char *summary;
};

const CommandStyle kCommands[] = {
    {"crush/check", &crush_check_command,
     "checks a deck variable (number range, integer, choice, restart file); error names it and what is allowed"},
    {"crush/error", &crush_error_command, "ends the run with an error message (exit status 1)"},
    {"crush/run_scope", &crush_run_scope_command,
     "mark | restore: a driver deck's next run as in a fresh process (its variables dropped, random() reseeded)"},
    {"crush/screen", &crush_screen_command, "the screen output of this world (partition) goes to FILE from now on"},
    {"crush/feed", &crush_feed_command,
     "creates a particle (STL polyhedron as a sphere clump) tracked by fix breakage/tavares"},
    {"crush/stl", &crush_stl_command,
     "volume, mass, size and reach of a particle STL file (ASCII or binary) as deck variables"},
};

const StyleInfo kContactModels[] = {
    {"pair/wall model", "hysteretic/linear",
     "normal: hysteretic linear spring (loading K_nl, unloading K_nl/e^2), no viscous term"},
    {"pair/wall model", "linear/coulomb",
     "tangential: linear spring, static/dynamic Coulomb limit (with hysteretic/linear)"},
    {"combination", "model hysteretic/linear tangential linear/coulomb",
     "rolling_friction off or epsd2; cohesion off; surface default"},
};

}  // namespace

void register_styles(LAMMPS_NS::LAMMPS *lmp) {
  register_contact_styles();
  if (!lmp || !lmp->modify) return;
  for (const FixStyle &f : kFixes) add_fix_style(lmp, f.name, f.create);
  if (lmp->input)
    for (const CommandStyle &c : kCommands) add_command_style(lmp, c.name, c.run);
}

std::vector<StyleInfo> registered_styles() {
  std::vector<StyleInfo> out;
  for (const FixStyle &f : kFixes) out.push_back({"fix", f.name, f.summary});
  for (const CommandStyle &c : kCommands) out.push_back({"command", c.name, c.summary});
  for (const StyleInfo &m : kContactModels) out.push_back(m);
  return out;
}

}  // namespace crush::glue

// Interposes on the library's LAMMPS::post_create(); see the top of this file.
void LAMMPS_NS::LAMMPS::post_create() {
  using PostCreate = void (*)(LAMMPS_NS::LAMMPS *);
  static const auto library_post_create =
      reinterpret_cast<PostCreate>(dlsym(RTLD_NEXT, "_ZN9LAMMPS_NS6LAMMPS11post_createEv"));
  if (library_post_create) library_post_create(this);
  crush::glue::register_styles(this);
  crush::glue::forget_feeds(this);  // after `clear`: the fixes they were fed to are gone
}
