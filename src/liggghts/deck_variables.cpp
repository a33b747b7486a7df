// A variable the deck file itself names only after its first run (e.g. `write_restart ${file}` at
// its end) counts as read.
// Interposes on the library's Variable::find, Variable::set(int, char **) and Run::command (this
// executable exports its symbols, and the library calls them through its PLT, as
// src/liggghts/style_registry.cpp's post_create()); each runs the library's own after recording.
#include "liggghts/deck_variables.h"

#include <dlfcn.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "error.h"
#include "input.h"
#include "lammps.h"
#include "run.h"
#include "variable.h"

#include "model/deck_variables.h"

namespace crush::glue {
namespace {

struct DeckVariables {
  bool watching = false;  // from the start of the input to the first run
  std::string deck_text;  // the -in file: a variable it names after its first run counts as read
  std::vector<std::string> given;
  std::set<std::string> read;
  std::vector<std::string> declared;
};
DeckVariables g_deck;

template <typename Function>
Function library(const char *symbol) {
  return reinterpret_cast<Function>(dlsym(RTLD_NEXT, symbol));
}

// At the first run: the command line's variables that the deck did not read.
void check_deck_variables(LAMMPS_NS::LAMMPS *lmp) {
  if (!g_deck.watching) return;
  g_deck.watching = false;
  const char *mode = lmp->input->variable->retrieve(const_cast<char *>("unused_vars"));
  const std::string how = mode ? mode : "error";
  if (how != "error" && how != "warn")
    lmp->error->all(FLERR, ("variable unused_vars: '" + how + "' is not allowed; allowed are error, warn").c_str());
  std::vector<std::string> unused = crush::unused_variables(g_deck.given, g_deck.read);
  unused.erase(std::remove_if(unused.begin(), unused.end(),
                              [](const std::string &name) {
                                return name == "unused_vars" || crush::names_variable(g_deck.deck_text, name);
                              }),
               unused.end());
  const std::string message = crush::unused_variables_message(unused, g_deck.declared);
  if (message.empty()) return;
  if (how == "warn") lmp->error->warning(FLERR, (message + " (-var unused_vars warn)").c_str());
  else lmp->error->all(FLERR, (message + "; a driver that passes more variables than a deck reads gives -var unused_vars warn").c_str());
}

}  // namespace

void watch_deck_variables(int argc, char **argv) {
  g_deck = DeckVariables{};
  g_deck.given = crush::command_line_variables(argc, argv);
  for (int i = 1; i + 1 < argc; ++i)
    if (!std::strcmp(argv[i], "-in") || !std::strcmp(argv[i], "-i")) {
      std::ifstream in(argv[i + 1]);
      std::stringstream text;
      text << in.rdbuf();
      g_deck.deck_text = text.str();
    }
  g_deck.watching = !g_deck.given.empty();
}

}  // namespace crush::glue

int LAMMPS_NS::Variable::find(char *name) {
  using Find = int (*)(Variable *, char *);
  static const auto library_find = crush::glue::library<Find>("_ZN9LAMMPS_NS8Variable4findEPc");
  if (crush::glue::g_deck.watching && name) crush::glue::g_deck.read.insert(name);
  return library_find(this, name);
}

void LAMMPS_NS::Variable::set(int narg, char **arg) {
  using Set = void (*)(Variable *, int, char **);
  static const auto library_set = crush::glue::library<Set>("_ZN9LAMMPS_NS8Variable3setEiPPc");
  if (crush::glue::g_deck.watching && narg >= 2 && !std::strcmp(arg[1], "index"))
    crush::glue::g_deck.declared.emplace_back(arg[0]);
  library_set(this, narg, arg);
}

void LAMMPS_NS::Run::command(int narg, char **arg, bigint nsteps) {
  using Command = void (*)(Run *, int, char **, bigint);
  static const auto library_command = crush::glue::library<Command>("_ZN9LAMMPS_NS3Run7commandEiPPcl");
  crush::glue::check_deck_variables(lmp);
  library_command(this, narg, arg, nsteps);
}
