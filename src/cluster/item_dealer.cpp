#include "cluster/item_dealer.h"

#include <chrono>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <exception>
#include <functional>
#include <list>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include <fmt/core.h>
#include <mpi.h>

#include "cluster/mpi_session.h"
#include "core/error.h"

namespace raycast {
namespace {

enum Tag : int {
    Request = 1,  // rank -> 0: one int, how many items it wants
    Assign,       // 0 -> rank: the items granted; fewer than asked means there are no more
    Result,       // rank -> 0: the item (an int), then its result's bytes
    Bye,          // rank -> 0: empty; the rank sends nothing more in this deal
};

// Between polls that found nothing to do. Blocking MPI calls would spin a core (Open MPI polls
// its shared-memory queues), which the render threads need; a sleep gives it back. Rank 0's
// sleeps double while nothing comes, from 50 us to 2 ms (each wake-up costs CPU time the render
// threads lose; the items each rank holds in advance cover the delay). Another rank waits on its
// threads' results instead, and polls only for an answer or a send under way.
constexpr std::chrono::microseconds shortestPause{50}, longestPause{2000};
constexpr auto resultWait = std::chrono::milliseconds(10);  // then a look at the cancel flag
// Items another rank holds per thread (being rendered or waiting): it asks for more once it
// holds half of them or fewer, so that a request brings several and the rank never runs dry
// while rank 0 sleeps.
constexpr int itemsPerThread = 6;

void check(int code, const char* call) {
    if (code == MPI_SUCCESS) return;
    char text[MPI_MAX_ERROR_STRING];
    int length = 0;
    MPI_Error_string(code, text, &length);
    throw Error(fmt::format("MPI: {} failed: {}", call, std::string(text, static_cast<std::size_t>(length))));
}

bool isSet(const std::atomic<bool>* flag) { return flag && flag->load(std::memory_order_relaxed); }

// `count` threads running `body`; the first exception is kept for rethrow() and raises `failed`.
class Producers {
public:
    Producers(int count, const std::function<void()>& body, std::atomic<bool>& failed) : alive_(count) {
        for (int i = 0; i < count; ++i)
            threads_.emplace_back([this, body, &failed] {
                try {
                    body();
                } catch (...) {
                    keep(std::current_exception());
                    failed.store(true);
                }
                alive_.fetch_sub(1, std::memory_order_release);
            });
    }
    ~Producers() { join(); }

    bool finished() const { return alive_.load(std::memory_order_acquire) == 0; }
    void join() {
        for (std::thread& t : threads_)
            if (t.joinable()) t.join();
    }
    void keep(std::exception_ptr error) {
        std::lock_guard lock(mutex_);
        if (!error_) error_ = error;
    }
    void rethrow() {
        join();
        if (error_) std::rethrow_exception(error_);
    }

private:
    std::atomic<int> alive_;
    std::vector<std::thread> threads_;
    std::mutex mutex_;
    std::exception_ptr error_;
};

// Rank 0: deals the items, renders some itself, consumes all, until every other rank said bye.
void assemble(const MpiSession& session, std::span<const int> items, int slots, DealtWork& work,
              const std::atomic<bool>* cancel) {
    std::atomic<std::size_t> next{0}, consumed{0};
    std::atomic<bool> failed{false};
    const auto take = [&]() -> std::optional<int> {
        if (isSet(cancel) || failed.load()) return std::nullopt;
        const std::size_t i = next.fetch_add(1);
        if (i >= items.size()) return std::nullopt;
        return items[i];
    };
    Producers local(slots, [&] {
        std::vector<std::byte> result;
        while (const std::optional<int> item = take()) {
            result.clear();
            work.produce(*item, result);
            work.consume(*item, result);
            consumed.fetch_add(1);
        }
    }, failed);

    struct Incoming {
        MPI_Request request;
        std::vector<std::byte> bytes;
    };
    std::list<Incoming> incoming;
    int byes = 0;
    auto pause = shortestPause;
    try {
    while (byes < session.size() - 1 || !incoming.empty()) {
        bool busy = false;
        int found = 0;
        MPI_Message message;
        MPI_Status status;
        check(MPI_Improbe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &found, &message, &status), "MPI_Improbe");
        if (found) {
            busy = true;
            if (status.MPI_TAG == Request) {
                int wanted = 0;
                check(MPI_Mrecv(&wanted, 1, MPI_INT, &message, MPI_STATUS_IGNORE), "MPI_Mrecv");
                std::vector<int> granted;
                while (static_cast<int>(granted.size()) < wanted)
                    if (const std::optional<int> item = take()) granted.push_back(*item);
                    else break;
                check(MPI_Send(granted.data(), static_cast<int>(granted.size()), MPI_INT, status.MPI_SOURCE, Assign,
                               MPI_COMM_WORLD),
                      "MPI_Send");
            } else if (status.MPI_TAG == Result) {
                int size = 0;
                check(MPI_Get_count(&status, MPI_BYTE, &size), "MPI_Get_count");
                Incoming& in = incoming.emplace_back();
                in.bytes.resize(static_cast<std::size_t>(size));
                check(MPI_Imrecv(in.bytes.data(), size, MPI_BYTE, &message, &in.request), "MPI_Imrecv");
            } else {
                check(MPI_Mrecv(nullptr, 0, MPI_BYTE, &message, MPI_STATUS_IGNORE), "MPI_Mrecv");
                ++byes;
            }
        }
        for (auto in = incoming.begin(); in != incoming.end();) {
            int done = 0;
            check(MPI_Test(&in->request, &done, MPI_STATUS_IGNORE), "MPI_Test");
            if (!done) {
                ++in;
                continue;
            }
            busy = true;
            int item = 0;
            std::memcpy(&item, in->bytes.data(), sizeof item);
            try {
                if (!failed.load()) {
                    work.consume(item, std::span(in->bytes).subspan(sizeof item));
                    consumed.fetch_add(1);
                }
            } catch (...) {
                local.keep(std::current_exception());
                failed.store(true);
            }
            in = incoming.erase(in);
        }
        pause = busy ? shortestPause : std::min(2 * pause, longestPause);
        if (!busy) std::this_thread::sleep_for(pause);
    }
    } catch (...) {
        failed.store(true);  // the local threads stop at their next item
        throw;
    }
    local.rethrow();
    if (!isSet(cancel) && consumed.load() != items.size())
        throw Error(fmt::format("{} of {} parts of the render are missing: a rank stopped before rendering its share",
                                items.size() - consumed.load(), items.size()));
}

// Any other rank: asks rank 0 for items, renders them on its threads, sends the results back.
void serve(int slots, const DealtWork& work, const std::atomic<bool>* cancel) {
    std::mutex mutex;
    std::condition_variable wake;  // a render thread: items came, or there are no more
    std::condition_variable resulted;  // the MPI thread: a result is in the outbox
    std::deque<int> queue;         // granted, not yet started
    int rendering = 0;             // started, result not yet in the outbox
    bool noMore = false;           // rank 0 has no more items for this rank (or it stops)
    std::deque<std::vector<std::byte>> outbox;
    std::atomic<bool> failed{false};
    Producers local(slots, [&] {
        for (;;) {
            int item = 0;
            {
                std::unique_lock lock(mutex);
                wake.wait(lock, [&] { return !queue.empty() || noMore; });
                if (queue.empty()) return;
                item = queue.front();
                queue.pop_front();
                ++rendering;
            }
            std::vector<std::byte> result(sizeof item);
            std::memcpy(result.data(), &item, sizeof item);
            work.produce(item, result);
            {
                std::lock_guard lock(mutex);
                outbox.push_back(std::move(result));
                --rendering;
            }
            resulted.notify_one();
        }
    }, failed);

    struct Outgoing {
        MPI_Request request;
        std::vector<std::byte> bytes;
    };
    std::list<Outgoing> outgoing;
    bool asking = false;  // a request is on its way, its answer not yet read
    int asked = 0;
    try {
    for (;;) {
        bool busy = false;
        const bool stop = isSet(cancel) || failed.load();
        std::deque<std::vector<std::byte>> ready;
        {
            std::lock_guard lock(mutex);
            ready.swap(outbox);
        }
        for (std::vector<std::byte>& bytes : ready) {
            Outgoing& out = outgoing.emplace_back();
            out.bytes = std::move(bytes);
            check(MPI_Isend(out.bytes.data(), static_cast<int>(out.bytes.size()), MPI_BYTE, 0, Result, MPI_COMM_WORLD,
                            &out.request),
                  "MPI_Isend");
            busy = true;
        }
        for (auto out = outgoing.begin(); out != outgoing.end();) {
            int done = 0;
            check(MPI_Test(&out->request, &done, MPI_STATUS_IGNORE), "MPI_Test");
            out = done ? outgoing.erase(out) : std::next(out);
        }
        if (!asking && !noMore) {
            std::unique_lock lock(mutex);
            if (stop) {
                noMore = true;
                queue.clear();
                wake.notify_all();
            } else if (const int wanted = itemsPerThread * slots - static_cast<int>(queue.size()) - rendering;
                       2 * wanted >= itemsPerThread * slots) {
                lock.unlock();
                check(MPI_Send(&wanted, 1, MPI_INT, 0, Request, MPI_COMM_WORLD), "MPI_Send");
                asking = true;
                asked = wanted;
                busy = true;
            }
        }
        if (asking) {
            int found = 0;
            MPI_Message message;
            MPI_Status status;
            check(MPI_Improbe(0, Assign, MPI_COMM_WORLD, &found, &message, &status), "MPI_Improbe");
            if (found) {
                int count = 0;
                check(MPI_Get_count(&status, MPI_INT, &count), "MPI_Get_count");
                std::vector<int> granted(static_cast<std::size_t>(count));
                check(MPI_Mrecv(granted.data(), count, MPI_INT, &message, MPI_STATUS_IGNORE), "MPI_Mrecv");
                {
                    std::lock_guard lock(mutex);
                    if (!stop) queue.insert(queue.end(), granted.begin(), granted.end());
                    if (count < asked || stop) noMore = true;
                }
                wake.notify_all();
                asking = false;
                busy = true;
            }
        }
        if (noMore && !asking && local.finished() && outgoing.empty()) {
            std::lock_guard lock(mutex);
            if (outbox.empty()) break;
        }
        if (busy) continue;
        if (asking || !outgoing.empty()) {
            std::this_thread::sleep_for(shortestPause);
        } else {
            std::unique_lock lock(mutex);
            resulted.wait_for(lock, resultWait, [&] { return !outbox.empty(); });
        }
    }
    } catch (...) {
        {
            std::lock_guard lock(mutex);  // the local threads finish their item and end
            noMore = true;
            queue.clear();
        }
        wake.notify_all();
        throw;
    }
    check(MPI_Send(nullptr, 0, MPI_BYTE, 0, Bye, MPI_COMM_WORLD), "MPI_Send");
    local.rethrow();
}

}  // namespace

void dealItems(const MpiSession& session, std::span<const int> items, int slots, DealtWork& work,
               const std::atomic<bool>* cancel) {
    if (session.assembles())
        assemble(session, items, slots, work, cancel);
    else
        serve(slots, work, cancel);
}

}  // namespace raycast
