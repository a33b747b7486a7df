// crush-post: the ledgers of runs that ended as planned (docs/runs.md). A run that was interrupted
// (its ledger header has interrupted=SIGNAL, written by liggghts-crush on a stop signal), failed
// (failed=error in its header, or its folder has the FAILED mark of scripts/sweep), or has not
// finished (status=running: still running, killed, disk full; or the RUNNING mark of scripts/sweep)
// left a product that is not the run's: reading one is an error unless the command line says
// --allow-incomplete (then a warning names it).
#ifndef CRUSH_POST_RUN_LEDGER_H
#define CRUSH_POST_RUN_LEDGER_H

#include "model/ledger.h"

#include <optional>
#include <string>

namespace crush::post {

void set_allow_incomplete(bool allow);
bool allow_incomplete();

// Why the run of this ledger is incomplete, in words; nullopt for a complete run.
std::optional<std::string> incomplete_reason(const std::string &path, const LedgerHeader &header);

// read_ledger, then the check above: throws std::runtime_error naming the file and the reason.
Ledger read_run_ledger(const std::string &path);

// The scene of a run in words, from its ledger header: "rotary impact, 1000 rpm, shape 7, seed 1",
// "impact plate, 25.2 m/s, shape 5, seed 3", "stream, 1000 rpm, 0.1 kg/s, seed 1" (figure titles).
std::string scene_title(const LedgerHeader &header);

// scene_title of the ledger.csv in a run folder; "" when there is none or it cannot be read.
std::string run_scene_title(const std::string &run_dir);

}  // namespace crush::post

#endif
