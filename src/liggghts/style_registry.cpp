// The only file that reaches into LIGGGHTS's private members.
//
// Modify::fix_map is private and Input::command_map is protected; so are the variable names and
// the random generators of Variable (crush/run_scope). The
// explicit-instantiation access idiom below is the one legal way to name them from outside: access
// checks do not apply to the template arguments of an explicit instantiation.
//
// `clear` destroys Modify and Force and builds new ones with only the built-in styles. Input::clear()
// then calls LAMMPS::post_create() through the PLT of libliggghts.so, so the definition of
// post_create() in this executable (which exports its symbols) interposes on the library's: it runs
// the library's own post_create() and registers our styles again. The LAMMPS constructor calls it
// too; main() registers explicitly as well, so nothing depends on how the library binds that call.
// After `clear` it also forgets the particles crush/feed queued for the fixes that are gone.

#include "liggghts/style_registry.h"

#include <dlfcn.h>

#include <map>

#include "fix.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"

#include "random_mars.h"
#include "variable.h"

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

namespace crush::glue {
namespace {

template <typename Tag, typename Tag::type Member>
struct MemberThief {
  friend typename Tag::type stolen(Tag) { return Member; }
};

struct FixMapTag {
  using type = std::map<std::string, FixCreator> *LAMMPS_NS::Modify::*;
  friend type stolen(FixMapTag);
};
struct CommandMapTag {
  using type = std::map<std::string, CommandCreator> *LAMMPS_NS::Input::*;
  friend type stolen(CommandMapTag);
};

struct VariableCountTag {
  using type = int LAMMPS_NS::Variable::*;
  friend type stolen(VariableCountTag);
};
struct VariableNamesTag {
  using type = char **LAMMPS_NS::Variable::*;
  friend type stolen(VariableNamesTag);
};
struct RandomEqualTag {
  using type = LAMMPS_NS::RanMars *LAMMPS_NS::Variable::*;
  friend type stolen(RandomEqualTag);
};
struct RandomAtomTag {
  using type = LAMMPS_NS::RanMars *LAMMPS_NS::Variable::*;
  friend type stolen(RandomAtomTag);
};

template struct MemberThief<FixMapTag, &LAMMPS_NS::Modify::fix_map>;
template struct MemberThief<CommandMapTag, &LAMMPS_NS::Input::command_map>;
template struct MemberThief<VariableCountTag, &LAMMPS_NS::Variable::nvar>;
template struct MemberThief<VariableNamesTag, &LAMMPS_NS::Variable::names>;
template struct MemberThief<RandomEqualTag, &LAMMPS_NS::Variable::randomequal>;
template struct MemberThief<RandomAtomTag, &LAMMPS_NS::Variable::randomatom>;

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
  auto &fixes = *(lmp->modify->*stolen(FixMapTag{}));
  for (const FixStyle &f : kFixes) fixes[f.name] = f.create;
  if (lmp->input) {
    auto &commands = *(lmp->input->*stolen(CommandMapTag{}));
    for (const CommandStyle &c : kCommands) commands[c.name] = c.run;
  }
}

std::vector<std::string> variable_names(LAMMPS_NS::LAMMPS *lmp) {
  std::vector<std::string> out;
  if (!lmp || !lmp->input || !lmp->input->variable) return out;
  LAMMPS_NS::Variable *v = lmp->input->variable;
  const int n = v->*stolen(VariableCountTag{});
  char **names = v->*stolen(VariableNamesTag{});
  for (int i = 0; i < n; ++i) out.emplace_back(names[i]);
  return out;
}

void reset_variable_random(LAMMPS_NS::LAMMPS *lmp) {
  if (!lmp || !lmp->input || !lmp->input->variable) return;
  LAMMPS_NS::Variable *v = lmp->input->variable;
  for (LAMMPS_NS::RanMars *LAMMPS_NS::Variable::*member : {stolen(RandomEqualTag{}), stolen(RandomAtomTag{})}) {
    delete (v->*member);
    (v->*member) = nullptr;
  }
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
