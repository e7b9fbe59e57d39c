// The Open MPI settings raycast picks for its job before MPI_Init, each only where the user chose
// none (by `mpirun --mca`, an OMPI_MCA_ variable or a parameter file), and only where it cannot
// slow a job across machines (docs/cluster.md, "Start and end").
#pragma once

#include <string_view>

namespace raycast {

// Sets the defaults below in this process's environment, where Open MPI's MPI_Init reads them.
//  - mpi_yield_when_idle = 0: Open MPI would otherwise yield the core whenever a look at its queues
//    finds nothing, once it runs more ranks than cores, handing the rest of a time slice away at
//    every look between two tiles; raycast's waits sleep on their own.
//  - pml = ob1, when every rank of the job runs on this machine: the messages then all go through
//    shared memory (ob1's vader transport), and MPI_Init does not open and probe the
//    transports for networks (the cm PML's libraries for Omni-Path and libfabric), a large part of
//    every rank's start on a machine that has none (docs/cluster.md).
void chooseMcaDefaults();

// Whether the text of an Open MPI parameter file ("name = value" lines, # comments) chooses a PML
// or an MTL itself: names one, or excludes ob1 ("^ob1"). Excluding others ("pml = ^ucx", as
// Debian's system file does) leaves the choice open.
bool choosesMessageLayer(std::string_view parameterFile);

}  // namespace raycast
