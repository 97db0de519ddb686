#pragma once
// A thread-safe single-slot hand-off where the latest value wins: the producer never waits for a slow
// consumer; a value that is overwritten before anyone took it counts as dropped (issue 5, issue 7: "latest
// frame wins when the consumer is slow, with a count of dropped frames").
//   LatestSlot<FrameResult> slot;   slot.put(result);            // producer thread
//   if (auto r = slot.take()) show(*r);                           // consumer thread, never blocks
//   auto r = slot.wait_take(std::chrono::milliseconds(100));      // or waits up to a timeout

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>

namespace ers::pipeline {

/// Thread-safety: every member may be called from any thread concurrently.
template <typename T>
class LatestSlot {
  public:
    /// Stores `value`, replacing (and counting as dropped) one that was never taken.
    void put(T value) {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            if (value_) ++dropped_;
            value_ = std::move(value);
            ++put_count_;
        }
        ready_.notify_all();
    }
    /// The newest value if there is one not yet taken; never blocks.
    std::optional<T> take() {
        std::lock_guard<std::mutex> lock(mutex_);
        std::optional<T> out = std::move(value_);
        value_.reset();
        return out;
    }
    /// Waits up to `timeout` for a value (or until close()), then takes it.
    template <typename Rep, typename Period>
    std::optional<T> wait_take(std::chrono::duration<Rep, Period> timeout) {
        std::unique_lock<std::mutex> lock(mutex_);
        ready_.wait_for(lock, timeout, [&] { return value_.has_value() || closed_; });
        std::optional<T> out = std::move(value_);
        value_.reset();
        return out;
    }
    /// Wakes every waiter (the producer has finished).
    void close() {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            closed_ = true;
        }
        ready_.notify_all();
    }
    void reopen() {
        std::lock_guard<std::mutex> lock(mutex_);
        closed_ = false;
    }
    bool closed() const {
        std::lock_guard<std::mutex> lock(mutex_);
        return closed_;
    }
    /// Values overwritten before they were taken.
    std::uint64_t dropped() const {
        std::lock_guard<std::mutex> lock(mutex_);
        return dropped_;
    }
    std::uint64_t put_count() const {
        std::lock_guard<std::mutex> lock(mutex_);
        return put_count_;
    }

  private:
    mutable std::mutex mutex_;
    std::condition_variable ready_;
    std::optional<T> value_;
    std::uint64_t dropped_ = 0;
    std::uint64_t put_count_ = 0;
    bool closed_ = false;
};

}  // namespace ers::pipeline
