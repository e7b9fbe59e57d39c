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
#pragma once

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

    MpiSession();   // starts MPI_Init_thread (waits for it when the environment lacks the rank)
    ~MpiSession();  // waits, asleep, for every rank to get here, then MPI_Finalize
    MpiSession(const MpiSession&) = delete;
    MpiSession& operator=(const MpiSession&) = delete;

    int rank() const { return rank_; }
    int size() const { return size_; }
    bool assembles() const { return rank_ == 0; }  // rank 0 assembles and writes the outputs

    // Whether MPI_Init has returned: never waits.
    bool started() const;
    // Waits for MPI_Init; throws Error when MPI could not start. Every MPI call comes after it.
    void start() const;

    // Rank 0's `values`, on every rank (a broadcast, waited for asleep).
    void broadcast(std::vector<int>& values) const;

    // Ends every rank of the job with `status` (MPI_Abort): for an error on one rank, which the
    // others, waiting on it, could not otherwise learn of.
    [[noreturn]] void abort(int status) const;

private:
    void runMpi();  // the thread that initialises and finalises MPI

    int rank_ = 0, size_ = 1;
    bool known_ = false;  // the launcher's environment gave rank_ and size_
    mutable std::mutex mutex_;
    mutable std::condition_variable changed_;
    enum class State { Starting, Started, Failed, Finishing } state_ = State::Starting;
    std::string failure_;  // why MPI could not start
    std::thread mpi_;
};

}  // namespace raycast
