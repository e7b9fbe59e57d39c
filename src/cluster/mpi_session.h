// This process's part in an MPI job (Open MPI's mpirun, or any launcher that sets the PMI
// variables): MPI is initialised only when the process was started by such a launcher, so a
// plain `raycast render` neither needs nor touches MPI. Only the thread that made the session
// calls MPI (MPI_THREAD_FUNNELED): the ranks' render threads never do.
#pragma once

#include <vector>

namespace raycast {

class MpiSession {
public:
    // True when a launcher started this process as a rank of a job of more than one rank (its
    // environment says so); a job of one rank runs as a process on its own.
    static bool launched();

    MpiSession();   // MPI_Init_thread; throws Error when MPI cannot start
    ~MpiSession();  // waits, asleep, for every rank to get here, then MPI_Finalize
    MpiSession(const MpiSession&) = delete;
    MpiSession& operator=(const MpiSession&) = delete;

    int rank() const { return rank_; }
    int size() const { return size_; }
    bool assembles() const { return rank_ == 0; }  // rank 0 assembles and writes the outputs

    // Rank 0's `values`, on every rank (a broadcast, waited for asleep).
    void broadcast(std::vector<int>& values) const;

    // Ends every rank of the job with `status` (MPI_Abort): for an error on one rank, which the
    // others, waiting on it, could not otherwise learn of.
    [[noreturn]] void abort(int status) const;

private:
    int rank_ = 0, size_ = 1;
};

}  // namespace raycast
