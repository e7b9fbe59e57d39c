#include "cluster/item_dealer.h"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdint>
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

#include "cluster/guided_grants.h"
#include "cluster/idle_pause.h"
#include "cluster/mpi_session.h"
#include "core/error.h"
#include "render/render_options.h"

namespace raycast {
namespace {

enum Tag : int {
    Request = 1,  // rank -> 0: two ints, how many items it wants and how many it holds
    Assign,       // 0 -> rank: the items granted; fewer than asked means there are no more
    Result,       // rank -> 0: one or more results, each a Record and its bytes
    Bye,          // rank -> 0: empty; the rank sends nothing more in this deal
};

// Another rank asks again once it holds (being rendered or waiting) no more than half its last
// grant, or than `lowWater` items a thread, and asks for at least as many again: the answer has
// that many items' time to come while its threads work on.
int lowWater(ItemGrain grain) { return grain == ItemGrain::Fine ? 4 : 1; }
// Results travel together up to this many bytes (ten tiles' sums) or until the rank has nothing
// else to do: a message costs about as much as copying 64 KiB, and rank 0 needs the results
// only at the end.
constexpr std::size_t batchBytes = 64 * 1024;

struct Record {  // before each result in a Result message
    std::int32_t item;
    std::uint32_t unused = 0;
    std::uint64_t bytes;  // of the result that follows
};

void appendRecord(std::vector<std::byte>& batch, int item, std::span<const std::byte> result) {
    const Record record{item, 0, result.size()};
    const std::size_t at = batch.size();
    batch.resize(at + sizeof record + result.size());
    std::memcpy(batch.data() + at, &record, sizeof record);
    std::memcpy(batch.data() + at + sizeof record, result.data(), result.size());
}
constexpr auto resultWait = std::chrono::milliseconds(10);  // then a look at the cancel flag

void check(int code, const char* call) {
    if (code == MPI_SUCCESS) return;
    char text[MPI_MAX_ERROR_STRING];
    int length = 0;
    MPI_Error_string(code, text, &length);
    throw Error(fmt::format("MPI: {} failed: {}", call, std::string(text, static_cast<std::size_t>(length))));
}

bool isSet(const std::atomic<bool>* flag) { return flag && flag->load(std::memory_order_relaxed); }

// The first exception of any thread, for rethrow() once every thread has stopped.
class FirstError {
public:
    void keep(std::exception_ptr error) {
        std::lock_guard lock(mutex_);
        if (!error_) error_ = error;
        failed_.store(true);
    }
    template <class Body>
    void guard(const Body& body) {
        try {
            body();
        } catch (...) {
            keep(std::current_exception());
        }
    }
    bool failed() const { return failed_.load(); }
    void rethrow() {
        std::lock_guard lock(mutex_);
        if (error_) std::rethrow_exception(error_);
    }

private:
    std::mutex mutex_;
    std::exception_ptr error_;
    std::atomic<bool> failed_{false};
};

// `count` threads running `body`; an exception ends its thread and is kept in `errors`.
class Producers {
public:
    Producers(int count, const std::function<void()>& body, FirstError& errors) : alive_(count) {
        for (int i = 0; i < count; ++i)
            threads_.emplace_back([this, body, &errors] {
                errors.guard(body);
                alive_.fetch_sub(1, std::memory_order_release);
            });
    }
    ~Producers() { join(); }

    bool finished() const { return alive_.load(std::memory_order_acquire) == 0; }
    void join() {
        for (std::thread& t : threads_)
            if (t.joinable()) t.join();
    }

private:
    std::atomic<int> alive_;
    std::vector<std::thread> threads_;
};

// Rank 0: deals the items, renders some itself, consumes all, until every other rank said bye.
void assemble(const MpiSession& session, std::span<const int> items, int slots, ItemGrain grain, DealtWork& work,
              const std::atomic<bool>* cancel) {
    std::atomic<std::size_t> next{0}, consumed{0};
    // Rank 0 deals items up to here; the other ranks' first shares follow.
    const std::size_t dealt = items.size() - (session.size() - 1) * firstShare(items.size(), session.size());
    FirstError errors;
    const auto take = [&]() -> std::optional<int> {
        if (isSet(cancel) || session.stopped() || errors.failed()) return std::nullopt;
        const std::size_t i = next.fetch_add(1);
        if (i >= dealt) return std::nullopt;
        return items[i];
    };
    const auto render = [&](int item, std::vector<std::byte>& result) {
        result.clear();
        work.produce(item, result);
        work.consume(item, result);
        consumed.fetch_add(1);
    };
    const bool renders = grain == ItemGrain::Fine;  // this thread renders items too
    Producers local(renders ? slots - 1 : slots, [&] {
        std::vector<std::byte> result;
        while (const std::optional<int> item = take()) render(*item, result);
    }, errors);

    struct Incoming {
        MPI_Request request;
        std::vector<std::byte> bytes;
    };
    std::list<Incoming> incoming;
    int byes = 0;
    // Every message waiting: requests answered, results received and consumed. True if any was.
    const auto lookAtMessages = [&] {
        bool busy = false;
        for (;;) {
            int found = 0;
            MPI_Message message;
            MPI_Status status;
            check(MPI_Improbe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &found, &message, &status), "MPI_Improbe");
            if (!found) break;
            busy = true;
            if (status.MPI_TAG == Request) {
                int asked[2] = {0, 0};  // wanted, held
                check(MPI_Mrecv(asked, 2, MPI_INT, &message, MPI_STATUS_IGNORE), "MPI_Mrecv");
                std::vector<int> granted;
                const std::size_t grant = grantSize(dealt - std::min(next.load(), dealt),
                                                    static_cast<std::size_t>(std::max(asked[1], 0)), session.size(),
                                                    static_cast<std::size_t>(std::max(asked[0], 0)));
                while (granted.size() < grant)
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
            const std::span<const std::byte> batch(in->bytes);
            for (std::size_t at = 0; at < batch.size() && !errors.failed();) {
                Record record;
                std::memcpy(&record, batch.data() + at, sizeof record);
                at += sizeof record;
                errors.guard([&] {
                    work.consume(record.item, batch.subspan(at, record.bytes));
                    consumed.fetch_add(1);
                });
                at += record.bytes;
            }
            in = incoming.erase(in);
        }
        return busy;
    };

    std::vector<std::byte> result;
    bool rendering = renders;  // this thread still finds items to render
    IdlePause pause;
    try {
        for (;;) {
            // Until MPI has started, this thread only renders; then it waits for MPI. Told to stop,
            // it waits for nothing more, the other ranks' results nor MPI: no MPI call from then
            // on (the session ends the process).
            if (!rendering) session.start();
            if (session.stopped()) break;
            const bool busy = session.started() && session.start() && lookAtMessages();
            if (rendering) {
                if (const std::optional<int> item = take()) {
                    errors.guard([&] { render(*item, result); });
                    continue;
                }
                rendering = false;
            }
            if (byes == session.size() - 1 && incoming.empty()) break;
            if (busy) pause.reset();
            else pause.sleep();
        }
    } catch (...) {
        errors.keep(std::current_exception());  // the local threads stop at their next item
        throw;
    }
    local.join();
    if (session.stopped()) throw Interrupted();
    errors.rethrow();
    if (!isSet(cancel) && consumed.load() != items.size())
        throw Error(fmt::format("{} of {} parts of the render are missing: a rank stopped before rendering its share",
                                items.size() - consumed.load(), items.size()));
}

// Any other rank: renders its first share, asks rank 0 for more items, renders them on its
// threads, sends the results back.
void serve(const MpiSession& session, std::span<const int> items, int slots, ItemGrain grain, const DealtWork& work,
           const std::atomic<bool>* cancel) {
    std::mutex mutex;
    std::condition_variable wake;  // a render thread: items came, or there are no more
    std::condition_variable resulted;  // the MPI thread: a result is in the outbox
    const std::size_t share = firstShare(items.size(), session.size());
    const auto first = items.end() - static_cast<std::ptrdiff_t>((session.size() - session.rank()) * share);
    std::deque<int> queue(first, first + static_cast<std::ptrdiff_t>(share));  // granted, not yet started
    int rendering = 0;             // started, result not yet in the outbox
    bool noMore = false;           // rank 0 has no more items for this rank (or it stops)
    std::vector<std::byte> outbox;  // results not yet sent, each after its Record
    FirstError errors;
    const auto release = [&] {  // the local threads finish their item and end
        {
            std::lock_guard lock(mutex);
            noMore = true;
            queue.clear();
        }
        wake.notify_all();
    };
    const auto render = [&](int item) {
        std::vector<std::byte> result;
        work.produce(item, result);
        {
            std::lock_guard lock(mutex);
            appendRecord(outbox, item, result);
            --rendering;
        }
        resulted.notify_one();
    };
    const bool renders = grain == ItemGrain::Fine;  // this thread renders items too
    Producers local(renders ? slots - 1 : slots, [&] {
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
            render(item);
        }
    }, errors);

    struct Outgoing {
        MPI_Request request;
        std::vector<std::byte> bytes;
    };
    std::deque<Outgoing> outgoing;
    bool asking = false;  // a request is on its way, its answer not yet read
    int asked = 0, lastGrant = static_cast<int>(share);
    const int low = lowWater(grain) * slots;
    IdlePause pause;
    try {
        // Until MPI has started, this thread renders the first share too, holding its results.
        while (renders && !session.started() && !isSet(cancel) && !errors.failed()) {
            int item = 0;
            {
                std::lock_guard lock(mutex);
                if (queue.empty()) break;
                item = queue.front();
                queue.pop_front();
                ++rendering;
            }
            errors.guard([&] { render(item); });
        }
        // Told to stop, this thread waits for nothing more, MPI nor rank 0: no MPI call from then
        // on (the session ends the process).
        for (bool up = session.start(); up && !session.stopped();) {
            bool busy = false;
            const bool stop = isSet(cancel) || errors.failed();
            std::vector<std::byte> ready;
            {
                std::lock_guard lock(mutex);
                // Held back only while this thread has items to render next.
                if (outbox.size() >= batchBytes || !renders || queue.empty()) ready.swap(outbox);
            }
            if (!ready.empty()) {
                Outgoing& out = outgoing.emplace_back();
                out.bytes = std::move(ready);
                check(MPI_Isend(out.bytes.data(), static_cast<int>(out.bytes.size()), MPI_BYTE, 0, Result,
                                MPI_COMM_WORLD, &out.request),
                      "MPI_Isend");
                busy = true;
            }
            // Rank 0 takes the messages in the order they were sent (MPI's messages between two
            // ranks do not overtake), so the sends finish in about that order: the first one not
            // done ends the look (testing every send each round would cost the square of their
            // number when rank 0 falls behind).
            for (int done = 1; done && !outgoing.empty();) {
                check(MPI_Test(&outgoing.front().request, &done, MPI_STATUS_IGNORE), "MPI_Test");
                if (done) outgoing.pop_front();
            }
            if (!asking && !noMore) {
                std::unique_lock lock(mutex);
                if (stop) {
                    noMore = true;
                    queue.clear();
                    wake.notify_all();
                } else if (const int held = static_cast<int>(queue.size()) + rendering;
                           held <= std::max(low, lastGrant / 2)) {
                    const int wanted = 2 * low - std::min(held, low);
                    lock.unlock();
                    const int request[2] = {wanted, held};
                    check(MPI_Send(request, 2, MPI_INT, 0, Request, MPI_COMM_WORLD), "MPI_Send");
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
                        lastGrant = count;
                    }
                    wake.notify_all();
                    asking = false;
                    busy = true;
                }
            }
            std::optional<int> item;  // for this thread to render
            {
                std::lock_guard lock(mutex);
                if (renders && !queue.empty()) {
                    item = queue.front();
                    queue.pop_front();
                    ++rendering;
                } else if (noMore && !asking && queue.empty() && outbox.empty() && outgoing.empty() &&
                           local.finished()) {
                    break;
                }
            }
            if (item) {
                errors.guard([&] { render(*item); });
                continue;
            }
            if (busy) {
                pause.reset();
            } else if (renders || asking || !outgoing.empty()) {
                pause.sleep();
            } else {
                std::unique_lock lock(mutex);
                resulted.wait_for(lock, resultWait, [&] { return !outbox.empty(); });
            }
        }
    } catch (...) {
        release();
        throw;
    }
    if (session.stopped()) {
        release();
        local.join();
        throw Interrupted();
    }
    check(MPI_Send(nullptr, 0, MPI_BYTE, 0, Bye, MPI_COMM_WORLD), "MPI_Send");
    local.join();
    errors.rethrow();
}

}  // namespace

void dealItems(const MpiSession& session, std::span<const int> items, int slots, ItemGrain grain, DealtWork& work,
               const std::atomic<bool>* cancel) {
    if (session.assembles())
        assemble(session, items, slots, grain, work, cancel);
    else
        serve(session, items, slots, grain, work, cancel);
}

}  // namespace raycast
