#include "liggghts/partitions.h"

#include <mpi.h>

#include <vtkMPI.h>
#include <vtkMPICommunicator.h>
#include <vtkMPIController.h>

#include "lammps.h"
#include "universe.h"

namespace crush::glue {

void keep_vtk_in_partition(LAMMPS_NS::LAMMPS *lmp) {
  if (!lmp->universe->existflag) return;
  vtkMPICommunicatorOpaqueComm partition(&lmp->world);
  vtkMPICommunicator *communicator = vtkMPICommunicator::New();
  communicator->InitializeExternal(&partition);
  vtkMPIController *controller = vtkMPIController::New();
  controller->SetCommunicator(communicator);
  communicator->Delete();
  vtkMultiProcessController::SetGlobalController(controller);  // kept for the whole process
}

}  // namespace crush::glue
