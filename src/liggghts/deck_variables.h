// Every -var accounted for (src/model/deck_variables.h, docs/runs.md "Deck variables"): from the
// start of the input to its first `run`, the names the deck reads (LIGGGHTS's Variable::find, which
// every ${NAME}, v_NAME and `variable NAME ...` goes through) and the index-style variables it
// declares are recorded; at the first run, a command-line variable the deck never read is an error
// naming the deck's variables and a near miss. `-var unused_vars warn` makes it a warning (for
// drivers that pass one set of variables to several decks).
#ifndef CRUSH_LIGGGHTS_DECK_VARIABLES_H
#define CRUSH_LIGGGHTS_DECK_VARIABLES_H

namespace crush::glue {

// main(): after the LAMMPS instance has defined the command line's variables, before the input.
void watch_deck_variables(int argc, char **argv);

}  // namespace crush::glue

#endif
