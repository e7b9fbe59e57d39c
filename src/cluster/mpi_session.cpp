#include "cluster/mpi_session.h"

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <optional>

#include <fmt/core.h>
#include <mpi.h>

#include "cluster/idle_pause.h"
#include "cluster/mca_defaults.h"
#include "core/error.h"
#include "render/render_options.h"

namespace raycast {
namespace {

// Told to stop, a wait looks at the flag this often (a signal handler cannot wake it).
constexpr auto stopLook = std::chrono::milliseconds(10);

enum class Waited { Done, Failed, Stopped };

// MPI_Wait, but asleep between tests (cluster/idle_pause.h): a rank that waits for a collective
// (rank 0's list of frames, the others' end) leaves its core to the ranks still working. Given up
// when the process is told to stop.
Waited waitAsleep(MPI_Request& request, const std::atomic<bool>& stop) {
    IdlePause pause;
    while (!stop.load()) {
        int done = 0;
        if (MPI_Test(&request, &done, MPI_STATUS_IGNORE) != MPI_SUCCESS) return Waited::Failed;
        if (done) return Waited::Done;
        pause.sleep();
    }
    return Waited::Stopped;
}

void broadcastAsleep(void* data, int count, MPI_Datatype type, const std::atomic<bool>& stop) {
    MPI_Request request;
    if (MPI_Ibcast(data, count, type, 0, MPI_COMM_WORLD, &request) != MPI_SUCCESS) throw Error("MPI: MPI_Ibcast failed");
    switch (waitAsleep(request, stop)) {
        case Waited::Done: return;
        case Waited::Failed: throw Error("MPI: MPI_Ibcast failed");
        case Waited::Stopped: throw Interrupted();
    }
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

MpiSession::MpiSession(const std::atomic<bool>& stop, const std::atomic<int>& stopSignal)
    : stop_(stop), stopSignal_(stopSignal) {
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
        start();  // the rank and size only MPI knows (no signal handler is installed yet)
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
    lock.lock();
    state_ = State::Finished;
    changed_.notify_all();
}

bool MpiSession::started() const {
    std::lock_guard lock(mutex_);
    return state_ != State::Starting || stopped();
}

bool MpiSession::start() const {
    std::unique_lock lock(mutex_);
    while (state_ == State::Starting)
        if (stopped()) return false;
        else changed_.wait_for(lock, stopLook);
    if (state_ == State::Failed) throw Error(failure_);
    return !stopped();
}

void MpiSession::endStopped() const {
    // The MPI thread may be in MPI_Init, waiting for a rank that died, or the ranks may be in a
    // collective: nothing that waits for them, no destructor, no MPI_Finalize. Nothing is being
    // written (the callers of MPI stop before they write), but the streams' text goes out. The
    // rank ends by its signal, as it would without the handler: the launcher sees a rank that
    // was ended, not one that failed.
    std::fflush(nullptr);
    const int signal = stopSignal_.load();
    std::signal(signal, SIG_DFL);
    std::raise(signal);
    std::_Exit(128 + signal);  // should the signal be blocked
}

MpiSession::~MpiSession() {
    // MPI_Finalize waits for every rank, spinning: the ranks done first (the others, while rank 0
    // writes the picture) wait here asleep instead.
    bool up = false;
    try {
        up = start();
    } catch (const Error&) {  // MPI failed to start: its thread has ended
    }
    if (stopped()) endStopped();
    if (up) {
        MPI_Request request;
        if (MPI_Ibarrier(MPI_COMM_WORLD, &request) == MPI_SUCCESS && waitAsleep(request, stop_) == Waited::Stopped)
            endStopped();
        std::unique_lock lock(mutex_);
        state_ = State::Finishing;
        changed_.notify_all();
        while (state_ != State::Finished)
            if (stopped()) endStopped();  // in MPI_Finalize, which waits for the other ranks
            else changed_.wait_for(lock, stopLook);
    }
    mpi_.join();
}

void MpiSession::broadcast(std::vector<int>& values) const {
    if (!start()) throw Interrupted();
    unsigned long long count = values.size();
    broadcastAsleep(&count, 1, MPI_UNSIGNED_LONG_LONG, stop_);
    values.resize(count);
    broadcastAsleep(values.data(), static_cast<int>(count), MPI_INT, stop_);
}

void MpiSession::abort(int status) const {
    try {
        if (start()) MPI_Abort(MPI_COMM_WORLD, status);
    } catch (const Error&) {  // MPI never started: nothing to end but this rank
    }
    if (stopped()) endStopped();  // mpirun ends the others
    std::_Exit(status);  // MPI_Abort does not return; should it, this rank still ends
}

}  // namespace raycast
