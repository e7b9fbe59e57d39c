// This process's part in an MPI job (Open MPI's mpirun, or any launcher that sets the PMI
// variables): MPI is initialised only when the process was started by such a launcher, so a
// plain `raycast render` neither needs nor touches MPI.
//
// MPI_Init takes long, most of it waiting for the launcher and the other ranks (docs/cluster.md),
// so it runs on a thread of its own while this one loads the scene and
// renders its first tiles: where the launcher's environment says this process's rank and the
// job's size, nothing before the first message needs MPI. That thread initialises MPI and, at
// the end, finalises it (the standard asks both of one thread, the "main thread"); in between,
// only the thread that made the session calls MPI (MPI_THREAD_SERIALIZED: the two never call
// at once), and the ranks' render threads never do.
//
// A rank told to stop stops waiting for the other ranks, whether MPI has started or not, and
// ends: MPI_Init, a barrier and MPI_Finalize wait for every rank, and one that died never comes.
// That is how Open MPI's mpirun ends a job when a rank dies (SIGTERM to the others, then SIGKILL
// a second later: docs/cluster.md); SIGINT and SIGTERM from a user are the same.
#pragma once

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace raycast {

class MpiSession {
public:
    // True when a launcher started this process as a rank of a job of more than one rank (its
    // environment says so); a job of one rank runs as a process on its own.
    static bool launched();

    // Starts MPI_Init_thread (waits for it when the environment lacks the rank). The process is
    // told to stop when `stop` turns true (a signal handler's flag), `stopSignal` holding the
    // signal's number by then.
    MpiSession(const std::atomic<bool>& stop, const std::atomic<int>& stopSignal);
    // Waits, asleep, for every rank to get here, then MPI_Finalize. Told to stop, or once it is
    // while it waits, it ends the process at once instead, by the signal (its default action),
    // without another MPI call: the caller has stopped writing, and what it would write is left
    // as it was.
    ~MpiSession();
    MpiSession(const MpiSession&) = delete;
    MpiSession& operator=(const MpiSession&) = delete;

    int rank() const { return rank_; }
    int size() const { return size_; }
    bool assembles() const { return rank_ == 0; }  // rank 0 assembles and writes the outputs

    // Whether start() would return at once (MPI_Init has returned, or the process is told to
    // stop): never waits.
    bool started() const;
    // Waits for MPI_Init or for the process to be told to stop: true when MPI is up (every MPI call
    // comes after it), false when told to stop first (then no MPI call may come: the caller winds
    // down, and this session ends the process). Throws Error when MPI could not start.
    bool start() const;
    // Whether the process is told to stop: from then on, no MPI call (a peer may be gone, and
    // this session ends the process without MPI).
    bool stopped() const { return stop_.load(); }

    // Rank 0's `values`, on every rank (a broadcast, waited for asleep); throws Interrupted when
    // told to stop first.
    void broadcast(std::vector<int>& values) const;

    // Ends every rank of the job with `status` (MPI_Abort): for an error on one rank, which the
    // others, waiting on it, could not otherwise learn of. Told to stop (mpirun is ending the
    // job), or before MPI is up, it ends this rank alone.
    [[noreturn]] void abort(int status) const;

private:
    void runMpi();  // the thread that initialises and finalises MPI
    [[noreturn]] void endStopped() const;  // the process, told to stop

    const std::atomic<bool>& stop_;
    const std::atomic<int>& stopSignal_;
    int rank_ = 0, size_ = 1;
    bool known_ = false;  // the launcher's environment gave rank_ and size_
    mutable std::mutex mutex_;
    mutable std::condition_variable changed_;
    enum class State { Starting, Started, Failed, Finishing, Finished } state_ = State::Starting;
    std::string failure_;  // why MPI could not start
    std::thread mpi_;
};

}  // namespace raycast
