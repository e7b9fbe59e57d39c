// MpiSession::launched() on its own, without MPI: the command asks it before it loads the MPI
// module (cluster/cluster_job.h), and a process on its own never loads Open MPI.
#include <cstdlib>
#include <string_view>

#include "cluster/mpi_session.h"

namespace raycast {

bool MpiSession::launched() {
    // A job of one rank has nothing to deal or to send: it renders as a process on its own and
    // leaves MPI alone, which spares it MPI_Init and MPI_Finalize (docs/cluster.md). Open MPI's
    // mpirun says the job's size (OMPI_COMM_WORLD_SIZE), PMI launchers too (PMI_SIZE, hydra);
    // PMIx ones (srun) give only the rank, and MPI_Init learns the size.
    for (const char* size : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
        if (const char* value = std::getenv(size)) return std::string_view(value) != "1";
    return std::getenv("PMIX_RANK") != nullptr;
}

}  // namespace raycast
