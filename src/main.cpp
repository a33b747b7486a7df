// liggghts-crush: LIGGGHTS with the project's styles. Runs any LIGGGHTS input like `liggghts`
// (same command-line switches), serially or under mpirun.
#include <mpi.h>

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "input.h"
#include "lammps.h"

#include "liggghts/deck_root.h"
#include "liggghts/deck_variables.h"
#include "liggghts/interruption.h"
#include "liggghts/partitions.h"
#include "liggghts/style_registry.h"
#include "model/version.h"

namespace {

bool asks_for_help(int argc, char **argv) {
  for (int i = 1; i < argc; ++i)
    if (!std::strcmp(argv[i], "-h") || !std::strcmp(argv[i], "-help")) return true;
  return false;
}

void print_project_styles() {
  std::printf("liggghts-crush %s: LIGGGHTS-PUBLIC 3.8.0 with these additional styles:\n",
              crush::version());
  for (const auto &s : crush::glue::registered_styles())
    std::printf("  %-16s %-36s %s\n", s.kind.c_str(), s.name.c_str(), s.summary.c_str());
  std::printf("\n");
}

}  // namespace

// Exit status: 0, 1 after an error (LIGGGHTS's, or a ledger that could not be marked complete), 128 + N
// after signal N (SIGTERM, SIGINT: the run stops at the end of its step and writes what it has, see
// liggghts/interruption.h).
int main(int argc, char **argv) {
  // Line by line also into a pipe or file (scripts/sweep's screen.txt, `tail -f`), so that what a
  // run printed is there when it is stopped or aborts.
  std::setvbuf(stdout, nullptr, _IOLBF, BUFSIZ);
  crush::glue::install_signal_handlers();
  MPI_Init(&argc, &argv);

  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0 && asks_for_help(argc, argv)) print_project_styles();

  // A -var value with a space that names a path reaches the deck as a link without (docs/runs.md).
  std::vector<std::string> args = crush::glue::without_spaced_paths(argc, argv, rank);
  std::vector<char *> words;
  for (std::string &word : args) words.push_back(word.data());
  words.push_back(nullptr);
  argv = words.data();

  auto *lmp = new LAMMPS_NS::LAMMPS(argc, argv, MPI_COMM_WORLD);
  crush::glue::silence_special_messages(lmp);
  crush::glue::keep_vtk_in_partition(lmp);  // -partition: VTK dumps within each partition
  crush::glue::register_styles(lmp);
  crush::glue::define_deck_root(lmp);  // ${crush_root}: where the decks find their includes
  crush::glue::watch_deck_variables(argc, argv);  // every -var read by the deck, checked at its first run
  lmp->input->file();
  const int signal = crush::glue::interruption_signal();
  if (signal) crush::glue::finish_interrupted(lmp, signal);
  // The input ran to its end: the ledgers' final write says status=complete (not after a signal).
  const bool complete = signal || crush::glue::complete_run(lmp);
  crush::glue::finished();  // no failed mark on the ledger
  delete lmp;
  crush::glue::release_locks();

  MPI_Finalize();
  return signal ? 128 + signal : complete ? 0 : 1;
}
