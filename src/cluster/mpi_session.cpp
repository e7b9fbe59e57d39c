#include "cluster/mpi_session.h"

#include <cstdlib>
#include <string_view>

#include <mpi.h>

#include "cluster/idle_pause.h"
#include "cluster/mca_defaults.h"
#include "core/error.h"

namespace raycast {
namespace {

// MPI_Wait, but asleep between tests (cluster/idle_pause.h): a rank that waits for a collective
// (rank 0's list of frames, the others' end) leaves its core to the ranks still working.
int waitAsleep(MPI_Request& request) {
    IdlePause pause;
    for (;;) {
        int done = 0;
        if (const int code = MPI_Test(&request, &done, MPI_STATUS_IGNORE); code != MPI_SUCCESS) return code;
        if (done) return MPI_SUCCESS;
        pause.sleep();
    }
}

void broadcastAsleep(void* data, int count, MPI_Datatype type) {
    MPI_Request request;
    if (MPI_Ibcast(data, count, type, 0, MPI_COMM_WORLD, &request) != MPI_SUCCESS || waitAsleep(request) != MPI_SUCCESS)
        throw Error("MPI: MPI_Ibcast failed");
}

}  // namespace

bool MpiSession::launched() {
    // A job of one rank has nothing to deal or to send: it renders as a process on its own and
    // leaves MPI alone, which spares it MPI_Init and MPI_Finalize (docs/cluster.md). Open MPI's
    // mpirun says the job's size (OMPI_COMM_WORLD_SIZE), PMI launchers too (PMI_SIZE, hydra);
    // PMIx ones (srun) give only the rank, and MPI_Init learns the size.
    for (const char* size : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
        if (const char* value = std::getenv(size)) return std::string_view(value) != "1";
    return std::getenv("PMIX_RANK") != nullptr;
}

MpiSession::MpiSession() {
    chooseMcaDefaults();
    int provided = MPI_THREAD_SINGLE;
    if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
        throw Error("MPI could not start");
    // Errors of MPI calls come back as codes (checked where made) instead of ending the job
    // silently, so that a rank can say what failed before it ends the job.
    MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
    if (provided < MPI_THREAD_FUNNELED) {
        MPI_Finalize();
        throw Error("this MPI library cannot run threads beside the one that calls it (MPI_THREAD_FUNNELED)");
    }
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() {
    // MPI_Finalize waits for every rank, spinning: the ranks done first (the others, while rank 0
    // writes the picture) wait here asleep instead.
    MPI_Request request;
    if (MPI_Ibarrier(MPI_COMM_WORLD, &request) == MPI_SUCCESS) waitAsleep(request);
    MPI_Finalize();
}

void MpiSession::broadcast(std::vector<int>& values) const {
    unsigned long long count = values.size();
    broadcastAsleep(&count, 1, MPI_UNSIGNED_LONG_LONG);
    values.resize(count);
    broadcastAsleep(values.data(), static_cast<int>(count), MPI_INT);
}

void MpiSession::abort(int status) const {
    MPI_Abort(MPI_COMM_WORLD, status);
    std::_Exit(status);  // MPI_Abort does not return; should it, this rank still ends
}

}  // namespace raycast
