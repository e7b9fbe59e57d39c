#include "cluster/mpi_session.h"

#include <cstdlib>
#include <optional>
#include <string_view>

#include <fmt/core.h>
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

std::optional<int> environmentNumber(std::initializer_list<const char*> names) {
    for (const char* name : names)
        if (const char* value = std::getenv(name)) {
            char* end = nullptr;
            const long number = std::strtol(value, &end, 10);
            if (end != value && *end == '\0' && number >= 0 && number < (1L << 30)) return static_cast<int>(number);
        }
    return std::nullopt;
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
    const std::optional<int> rank = environmentNumber({"OMPI_COMM_WORLD_RANK", "PMI_RANK"});
    const std::optional<int> size = environmentNumber({"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"});
    known_ = rank && size && *rank < *size;
    if (known_) {
        rank_ = *rank;
        size_ = *size;
    }
    mpi_ = std::thread([this] { runMpi(); });
    if (known_) return;
    try {
        start();  // the rank and size only MPI knows
    } catch (...) {
        mpi_.join();  // the thread ended when MPI failed to start
        throw;
    }
}

void MpiSession::runMpi() {
    int provided = MPI_THREAD_SINGLE;
    const bool initialised = MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided) == MPI_SUCCESS;
    std::string failure = initialised ? "" : "MPI could not start";
    int rank = 0, size = 1;
    if (initialised) {
        // Errors of MPI calls come back as codes (checked where made) instead of ending the job
        // silently, so that a rank can say what failed before it ends the job.
        MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
        MPI_Comm_rank(MPI_COMM_WORLD, &rank);
        MPI_Comm_size(MPI_COMM_WORLD, &size);
        if (provided < MPI_THREAD_SERIALIZED)
            failure = "this MPI library cannot be called from a thread other than the one that started it "
                      "(MPI_THREAD_SERIALIZED)";
        else if (known_ && (rank != rank_ || size != size_))
            failure = fmt::format("MPI says this is rank {} of {}, the launcher's environment rank {} of {}", rank,
                                  size, rank_, size_);
    }
    std::unique_lock lock(mutex_);
    if (!known_) {  // the constructor waits for these
        rank_ = rank;
        size_ = size;
    }
    failure_ = failure;
    state_ = failure.empty() ? State::Started : State::Failed;
    changed_.notify_all();
    if (failure.empty()) changed_.wait(lock, [&] { return state_ == State::Finishing; });
    lock.unlock();
    if (initialised) MPI_Finalize();
}

bool MpiSession::started() const {
    std::lock_guard lock(mutex_);
    return state_ != State::Starting;
}

void MpiSession::start() const {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return state_ != State::Starting; });
    if (state_ == State::Failed) throw Error(failure_);
}

MpiSession::~MpiSession() {
    // MPI_Finalize waits for every rank, spinning: the ranks done first (the others, while rank 0
    // writes the picture) wait here asleep instead.
    bool ready = true;
    try {
        start();
    } catch (const Error&) {
        ready = false;
    }
    if (ready) {
        MPI_Request request;
        if (MPI_Ibarrier(MPI_COMM_WORLD, &request) == MPI_SUCCESS) waitAsleep(request);
        std::lock_guard lock(mutex_);
        state_ = State::Finishing;
        changed_.notify_all();
    }
    mpi_.join();
}

void MpiSession::broadcast(std::vector<int>& values) const {
    start();
    unsigned long long count = values.size();
    broadcastAsleep(&count, 1, MPI_UNSIGNED_LONG_LONG);
    values.resize(count);
    broadcastAsleep(values.data(), static_cast<int>(count), MPI_INT);
}

void MpiSession::abort(int status) const {
    try {
        start();
        MPI_Abort(MPI_COMM_WORLD, status);
    } catch (const Error&) {  // MPI never started: nothing to end but this rank
    }
    std::_Exit(status);  // MPI_Abort does not return; should it, this rank still ends
}

}  // namespace raycast
