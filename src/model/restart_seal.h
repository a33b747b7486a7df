// The seal of a restart file (docs/runs.md "Restart files"): liggghts-crush appends to every
// restart file it writes a line of identity ("deck=NAME", the deck that wrote it) and 32 bytes: an
// opening mark, the size of what LIGGGHTS wrote, the FNV-1a hash of all before the seal, a closing
// mark (LIGGGHTS's read_restart stops before them). A file without an intact seal is refused before
// read_restart sees it: LIGGGHTS 3.8.0 reads an empty, cut-short or foreign file without checking
// its reads and can loop for ever on it.
#ifndef CRUSH_MODEL_RESTART_SEAL_H
#define CRUSH_MODEL_RESTART_SEAL_H

#include <string>

namespace crush {

constexpr int kRestartSealBytes = 32;

// Appends the identity text and the seal to the restart file at path (throws std::runtime_error
// when it cannot).
void seal_restart_file(const std::string &path, const std::string &identity);

// The identity text of an intact sealed file. Throws std::invalid_argument, with what is wrong in
// words ("... is empty (0 bytes)", "... is cut short or not a restart file of liggghts-crush (no
// seal at its end)", "... is damaged: ..."), otherwise.
std::string check_restart_seal(const std::string &path);

// The value of key in an identity text of "key=value" lines; "" when absent.
std::string identity_value(const std::string &identity, const std::string &key);

}  // namespace crush

#endif
