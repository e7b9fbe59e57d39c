// The processes one command runs on: this process alone, or, when an MPI launcher (mpirun)
// started it and raycast was built with MPI, the ranks of that job (docs/cluster.md). Rank 0
// assembles the pictures, writes the outputs and prints; the other ranks only render.
#pragma once

#include <atomic>
#include <memory>
#include <span>
#include <vector>

#include "cluster/item_dealer.h"
#include "render/tile_scheduler.h"

namespace raycast {

class ClusterJob;

class Job {
public:
    Job();  // joins the MPI job when there is one; throws Error when MPI cannot start
    ~Job();
    Job(const Job&) = delete;
    Job& operator=(const Job&) = delete;

    int  rank() const;
    int  ranks() const;
    bool assembles() const { return rank() == 0; }
    // Deals a pass's tiles over the ranks, or over this process's threads.
    TileScheduler& tiles();
    // Rank 0's `values` on every rank (what rank 0 decided from its view of the disk).
    void agree(std::vector<int>& values) const;
    // Deals the items over the ranks, one at a time per rank (cluster/item_dealer.h); in one
    // process, produces and consumes them in order.
    void deal(std::span<const int> items, DealtWork& work, const std::atomic<bool>* cancel) const;

    // Ends the whole job with `status` after an error on this rank (the others would wait for
    // it); a process on its own just returns it.
    int fail(int status) const;

private:
    // Under an MPI launcher, the MPI module's session and scheduler (cluster/cluster_job.h);
    // else this process's threads. shared_ptr: no deleter is needed in a build without MPI.
    std::shared_ptr<ClusterJob> cluster_;
    std::unique_ptr<TileScheduler> tiles_;
};

}  // namespace raycast
