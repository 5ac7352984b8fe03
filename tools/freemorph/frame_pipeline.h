#pragma once
// Rendering and writing overlap: frames are made in order on the calling thread (the renderer
// spreads each one over its own thread pool) and handed through a bounded queue to one writer
// thread, which writes, encodes and hashes them in the same order. A sequence so takes about the
// longer of the two, not their sum.
#include <atomic>
#include <chrono>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <utility>

#include "core/error.h"
#include "tools/freemorph/bounded_queue.h"

namespace fm::cli {

// Frames in flight between the renderer and the writer: enough to ride out one slow write,
// few enough that memory stays a few frames.
inline constexpr std::size_t kPipelineDepth = 3;

// Calls produce(i, stop) for i = 0 .. count - 1 on this thread and consume(i, item) with each
// result, in order, on a second thread. `stop` is set when the writer fails or `cancel` is set
// (it is checked at least every 50 ms); pass it to the render as its cancel flag so that a
// failure stops a long render at once. The writer's exception, if any, is rethrown here (it is
// the cause: the producer then only sees `stop`); else the producer's; else Cancelled if
// `cancel` was set. Whatever happens both threads have stopped when this returns.
template <class T>
void RunPipeline(int count, const std::atomic<bool>& cancel,
                 const std::function<T(int index, const std::atomic<bool>& stop)>& produce,
                 const std::function<void(int index, T& item)>& consume) {
  using Item = std::pair<int, T>;
  BoundedQueue<Item> queue(kPipelineDepth);
  std::atomic<bool> stop{false};
  std::exception_ptr writerError, producerError;

  std::thread writer([&] {
    try {
      Item item;
      for (;;) {
        if (cancel.load()) stop.store(true);
        if (stop.load()) break;
        const auto result = queue.Pop(item, std::chrono::milliseconds(50));
        if (result == BoundedQueue<Item>::PopResult::Done) break;
        if (result == BoundedQueue<Item>::PopResult::Timeout) continue;
        if (cancel.load()) break;
        consume(item.first, item.second);
      }
    } catch (...) {
      writerError = std::current_exception();
    }
    stop.store(true);
    queue.Abort();
  });

  try {
    for (int i = 0; i < count && !stop.load(); ++i) {
      T item = produce(i, stop);
      if (stop.load() || !queue.Push(Item(i, std::move(item)))) break;
    }
    queue.Close();
  } catch (...) {
    producerError = std::current_exception();
    stop.store(true);
    queue.Abort();
  }
  writer.join();
  if (writerError) std::rethrow_exception(writerError);
  if (cancel.load()) throw Cancelled();
  if (producerError) std::rethrow_exception(producerError);
}

}  // namespace fm::cli
