// What the MPI module (raycast-cluster.so, cluster/module_entry.cpp) gives the command's Job
// (app/job.h) for a process that an MPI launcher started: this rank's session, its tile
// scheduler and the dealing of items over the ranks. The command loads the module only then, so
// a process on its own never loads Open MPI's libraries (about 4.7 ms of CPU of every process:
// docs/speed.md, "Loading shared libraries").
//
// The module holds its own copy of the code it uses. Errors (Error, Interrupted) thrown there
// reach the command's handlers, which match them by their types' names (the Itanium C++ ABI
// that GCC and Clang follow on Linux compares type_info names, not addresses); those of the
// command's own work, thrown through the module's dealer, are the command's.
#pragma once

#include <atomic>
#include <span>
#include <vector>

#include "cluster/item_dealer.h"
#include "render/tile_scheduler.h"

namespace raycast {

class ClusterJob {
public:
    virtual ~ClusterJob() = default;  // MpiSession's end: waits for every rank, MPI_Finalize
    virtual int rank() const = 0;
    virtual int size() const = 0;
    virtual TileScheduler& tiles() = 0;                          // MpiTileScheduler
    virtual void broadcast(std::vector<int>& values) const = 0;  // MpiSession::broadcast
    virtual void deal(std::span<const int> items, DealtWork& work, const std::atomic<bool>* cancel) const = 0;
    [[noreturn]] virtual void abort(int status) const = 0;       // MpiSession::abort
};

inline constexpr const char* clusterEntryName = "raycast_join_cluster";
// Joins the job (MpiSession's constructor: `stop` and `stopSignal` as there); throws Error when
// MPI cannot start.
using ClusterEntry = ClusterJob* (*)(const std::atomic<bool>* stop, const std::atomic<int>* stopSignal);

}  // namespace raycast

extern "C" raycast::ClusterJob* raycast_join_cluster(const std::atomic<bool>* stop, const std::atomic<int>* stopSignal);
