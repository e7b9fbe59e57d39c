#include "app/job.h"

#include "render/tbb_tile_scheduler.h"

#ifdef RAYCAST_WITH_MPI
#include "app/interrupt.h"
#include "app/module_loader.h"
#include "cluster/cluster_job.h"
#include "cluster/mpi_session.h"
#endif

namespace raycast {
namespace {

void dealHere(std::span<const int> items, DealtWork& work, const std::atomic<bool>* cancel) {
    std::vector<std::byte> result;
    for (const int item : items) {
        if (cancel && cancel->load()) return;
        result.clear();
        work.produce(item, result);
        work.consume(item, result);
    }
}

}  // namespace

#ifdef RAYCAST_WITH_MPI
// The MPI module is loaded only for a process an MPI launcher started (cluster/cluster_job.h).
Job::Job() {
    if (MpiSession::launched()) {
        const auto join = reinterpret_cast<ClusterEntry>(moduleEntry("raycast-cluster.so", clusterEntryName, "MPI"));
        cluster_.reset(join(&interrupted, &interruptSignal));
    } else {
        tiles_ = std::make_unique<TbbTileScheduler>();
    }
}
TileScheduler& Job::tiles() { return cluster_ ? cluster_->tiles() : *tiles_; }
int Job::rank() const { return cluster_ ? cluster_->rank() : 0; }
int Job::ranks() const { return cluster_ ? cluster_->size() : 1; }
int Job::fail(int status) const {
    if (cluster_ && cluster_->size() > 1) cluster_->abort(status);
    return status;
}
void Job::agree(std::vector<int>& values) const {
    if (cluster_) cluster_->broadcast(values);
}
void Job::deal(std::span<const int> items, DealtWork& work, const std::atomic<bool>* cancel) const {
    if (cluster_) return cluster_->deal(items, work, cancel);
    dealHere(items, work, cancel);
}
#else
Job::Job() : tiles_(std::make_unique<TbbTileScheduler>()) {}
TileScheduler& Job::tiles() { return *tiles_; }
int Job::rank() const { return 0; }
int Job::ranks() const { return 1; }
int Job::fail(int status) const { return status; }
void Job::agree(std::vector<int>&) const {}
void Job::deal(std::span<const int> items, DealtWork& work, const std::atomic<bool>* cancel) const {
    dealHere(items, work, cancel);
}
#endif

Job::~Job() = default;

}  // namespace raycast
