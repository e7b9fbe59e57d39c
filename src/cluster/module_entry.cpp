// The MPI tile and frame schedulers as a loadable module (raycast-cluster.so): see
// cluster/cluster_job.h.
#include <memory>

#include "cluster/cluster_job.h"
#include "cluster/item_dealer.h"
#include "cluster/mpi_session.h"
#include "cluster/mpi_tile_scheduler.h"

namespace raycast {
namespace {

class MpiJob : public ClusterJob {
public:
    MpiJob(const std::atomic<bool>& stop, const std::atomic<int>& stopSignal)
        : session_(stop, stopSignal), tiles_(session_) {}
    int rank() const override { return session_.rank(); }
    int size() const override { return session_.size(); }
    TileScheduler& tiles() override { return tiles_; }
    void broadcast(std::vector<int>& values) const override { session_.broadcast(values); }
    void deal(std::span<const int> items, DealtWork& work, const std::atomic<bool>* cancel) const override {
        dealItems(session_, items, 1, ItemGrain::Coarse, work, cancel);
    }
    [[noreturn]] void abort(int status) const override { session_.abort(status); }

private:
    MpiSession session_;
    MpiTileScheduler tiles_;  // ends before the session
};

}  // namespace
}  // namespace raycast

extern "C" raycast::ClusterJob* raycast_join_cluster(const std::atomic<bool>* stop, const std::atomic<int>* stopSignal) {
    return new raycast::MpiJob(*stop, *stopSignal);
}
