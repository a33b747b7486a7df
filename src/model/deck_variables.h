// Every -var of a run accounted for (docs/runs.md "Deck variables"): a variable given on the
// command line that the deck never reads is a mistake (a typo, or a variable of another deck), not
// something to run without.
#ifndef CRUSH_MODEL_DECK_VARIABLES_H
#define CRUSH_MODEL_DECK_VARIABLES_H

#include <set>
#include <string>
#include <vector>

namespace crush {

// The names of the -var (or -v) NAME VALUE... arguments of a LIGGGHTS command line, in order.
std::vector<std::string> command_line_variables(int argc, char **argv);

// The candidate nearest to `name` by edit distance when it is a near miss (distance at most 2, and
// less than half the name's length); "" otherwise.
std::string near_miss(const std::string &name, const std::vector<std::string> &candidates);

// Whether a deck's text names variable `name`: ${name}, v_name, or $name for a one-letter name.
bool names_variable(const std::string &text, const std::string &name);

// The command-line variables the deck did not read, in command-line order.
std::vector<std::string> unused_variables(const std::vector<std::string> &given, const std::set<std::string> &read);

// "variable 'X' is not used by this deck; its variables are a, b, c; the nearest is 'Y'"; further
// unused ones are named after it. `declared` are the deck's own variables (index-style defaults).
std::string unused_variables_message(const std::vector<std::string> &unused, const std::vector<std::string> &declared);

}  // namespace crush

#endif
