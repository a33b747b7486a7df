// A file of breakage variables (docs/calibrating.md "Use a fit in any deck"): what a deck reads
// after input/common/breakage.in when run with -var breakage_file FILE, e.g. the breakage.in that
// crush-calibrate writes. Only these lines are allowed, so that a typo or a file of another kind
// is refused before the run instead of being read as LIGGGHTS commands:
//   blank lines and '#' comments;
//   variable tav_NAME equal NUMBER   (the equal-style parameters of input/common/breakage.in);
//   variable t10_norm|progeny|inherited index WORD   (the index variables of input/common/feed.in,
//   which count because the decks include feed.in after breakage.in);
//   variable beta_table index FILE   (the t_n table of progeny beta, a file that can be read).
#ifndef CRUSH_MODEL_BREAKAGE_FILE_H
#define CRUSH_MODEL_BREAKAGE_FILE_H

#include <string>
#include <vector>

namespace crush {

// The variable names a breakage file may set, equal-style ones first.
const std::vector<std::string> &breakage_file_equal_names();
const std::vector<std::string> &breakage_file_index_names();

// Checks the file's lines; throws std::invalid_argument "PATH:LINE: ...; allowed is ..." for the
// first line that is not allowed, "cannot read PATH" when it cannot be opened and "PATH sets no
// breakage variable" when it holds nothing but comments.
void check_breakage_file(const std::string &path);

}  // namespace crush

#endif
