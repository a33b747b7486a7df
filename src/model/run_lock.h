// One run per output folder (docs/runs.md "One run per folder"): OUT/run.lock holds the process
// id and host of the run that writes into OUT. A lock whose process no longer exists on this host
// (the run was killed) is stale and taken over.
#ifndef CRUSH_MODEL_RUN_LOCK_H
#define CRUSH_MODEL_RUN_LOCK_H

#include <string>

namespace crush {

// The lock file of an output folder.
std::string run_lock_path(const std::string &folder);

// Takes folder's lock for this process. Throws std::runtime_error when another live process holds
// it ("... is in use by another run: process N on HOST ..."), or when the lock cannot be written.
// Returns "" or, when a stale lock was taken over, a sentence saying so.
std::string take_run_lock(const std::string &folder);

// Removes folder's lock if this process holds it.
void release_run_lock(const std::string &folder);

}  // namespace crush

#endif
