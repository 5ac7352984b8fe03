#pragma once
// A first-in first-out queue of at most `capacity` items between one producing and one
// consuming thread: the producer waits while it is full, the consumer while it is empty.
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <mutex>
#include <optional>
#include <utility>

namespace fm::cli {

template <class T>
class BoundedQueue {
 public:
  explicit BoundedQueue(std::size_t capacity) : capacity_(capacity < 1 ? 1 : capacity) {}

  // Waits for room. False, dropping `item`, once the queue is closed or aborted.
  bool Push(T item) {
    std::unique_lock<std::mutex> lock(mutex_);
    notFull_.wait(lock, [&] { return items_.size() < capacity_ || closed_ || aborted_; });
    if (closed_ || aborted_) return false;
    items_.push_back(std::move(item));
    notEmpty_.notify_one();
    return true;
  }

  enum class PopResult { Item, Done, Timeout };

  // Waits up to `timeout` for the next item. Done once aborted, or closed with nothing left.
  PopResult Pop(T& out, std::chrono::milliseconds timeout) {
    std::unique_lock<std::mutex> lock(mutex_);
    if (!notEmpty_.wait_for(lock, timeout, [&] { return !items_.empty() || closed_ || aborted_; }))
      return PopResult::Timeout;
    if (aborted_ || items_.empty()) return PopResult::Done;
    out = std::move(items_.front());
    items_.pop_front();
    notFull_.notify_one();
    return PopResult::Item;
  }

  // No more items will come; the consumer still gets those queued.
  void Close() {
    std::lock_guard<std::mutex> lock(mutex_);
    closed_ = true;
    notEmpty_.notify_all();
    notFull_.notify_all();
  }

  // Both sides stop at once; queued items are dropped.
  void Abort() {
    std::lock_guard<std::mutex> lock(mutex_);
    aborted_ = true;
    items_.clear();
    notEmpty_.notify_all();
    notFull_.notify_all();
  }

 private:
  std::size_t capacity_;
  std::mutex mutex_;
  std::condition_variable notFull_, notEmpty_;
  std::deque<T> items_;
  bool closed_ = false, aborted_ = false;
};

}  // namespace fm::cli
