#include "app/job.h"

#include "render/tbb_tile_scheduler.h"

#ifdef RAYCAST_WITH_MPI
#include "app/interrupt.h"
#include "cluster/mpi_session.h"
#include "cluster/mpi_tile_scheduler.h"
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
Job::Job() {
    if (MpiSession::launched()) {
        session_ = std::make_shared<MpiSession>(interrupted, interruptSignal);
        tiles_ = std::make_unique<MpiTileScheduler>(*session_);
    } else {
        tiles_ = std::make_unique<TbbTileScheduler>();
    }
}
int Job::rank() const { return session_ ? session_->rank() : 0; }
int Job::ranks() const { return session_ ? session_->size() : 1; }
int Job::fail(int status) const {
    if (session_ && session_->size() > 1) session_->abort(status);
    return status;
}
void Job::agree(std::vector<int>& values) const {
    if (session_) session_->broadcast(values);
}
void Job::deal(std::span<const int> items, DealtWork& work, const std::atomic<bool>* cancel) const {
    if (session_) return dealItems(*session_, items, 1, ItemGrain::Coarse, work, cancel);
    dealHere(items, work, cancel);
}
#else
Job::Job() : tiles_(std::make_unique<TbbTileScheduler>()) {}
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
