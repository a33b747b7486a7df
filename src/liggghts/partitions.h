// liggghts-crush under `-partition` (several LIGGGHTS worlds in one mpirun, scripts/sweep --mode
// partitions): what LIGGGHTS 3.8.0 does not keep inside a partition by itself.
#ifndef CRUSH_LIGGGHTS_PARTITIONS_H
#define CRUSH_LIGGGHTS_PARTITIONS_H

namespace LAMMPS_NS {
class LAMMPS;
}

namespace crush::glue {

// Every VTK dump (custom/vtk, mesh/vtk) splits VTK's global MPI controller when it is created, a
// collective call; with the controller on all ranks of the universe, a partition that creates a
// dump waits for the other partitions to create one too, and hangs when they have finished. With
// partitions this gives VTK a global controller on the partition's own communicator before any
// dump exists (LIGGGHTS keeps a controller it finds). Nothing to do without partitions.
void keep_vtk_in_partition(LAMMPS_NS::LAMMPS *lmp);

}  // namespace crush::glue

#endif
