// liggghts-crush: LIGGGHTS with the project's styles. Runs any LIGGGHTS input like `liggghts`
// (same command-line switches), serially or under mpirun.
#include <mpi.h>

#include <csignal>
#include <cstdio>
#include <cstring>

#include "input.h"
#include "lammps.h"
#include "signal_handling.h"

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

// The same signal handling as the liggghts executable: SIGINT/SIGTERM stop the run cleanly at the
// next step (mpirun turns a Ctrl-C into SIGTERM), SIGUSR1 writes a restart.
void install_signal_handlers() {
  struct sigaction stop = {}, usr1 = {};
  stop.sa_handler = LAMMPS_NS::SignalHandler::int_handler;
  usr1.sa_handler = LAMMPS_NS::SignalHandler::usr1_handler;
  sigaction(SIGINT, &stop, nullptr);
  sigaction(SIGTERM, &stop, nullptr);
  sigaction(SIGUSR1, &usr1, nullptr);
}

}  // namespace

int main(int argc, char **argv) {
  install_signal_handlers();
  MPI_Init(&argc, &argv);

  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0 && asks_for_help(argc, argv)) print_project_styles();

  auto *lmp = new LAMMPS_NS::LAMMPS(argc, argv, MPI_COMM_WORLD);
  crush::glue::register_styles(lmp);
  lmp->input->file();
  delete lmp;

  MPI_Finalize();
  return 0;
}
