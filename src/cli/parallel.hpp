#pragma once
// Ordered parallel map over a stream: inputs come from `produce`, are
// processed by `work` on `jobs` threads (std::thread), and reach `consume`
// in input order. Inputs travel in chunks and at most a fixed number of
// chunks is in flight, so memory is bounded however long the stream is.
// produce and consume run on the calling thread; an exception from any of
// them stops the others and is rethrown here.
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace traj::cli {

// Worker count for -j: 0 means all cores.
unsigned resolve_jobs(unsigned requested);

template <class In, class Out, class Produce, class Work, class Consume>
void ordered_parallel(unsigned jobs, Produce&& produce, Work&& work, Consume&& consume, std::size_t chunk_size = 64) {
  struct Chunk {
    std::vector<In> in;
    std::vector<Out> out;
    std::size_t n = 0;
    bool done = false;
  };
  auto fill = [&](Chunk& c) {
    c.n = 0;
    c.done = false;
    if (c.in.size() < chunk_size) c.in.resize(chunk_size);
    if (c.out.size() < chunk_size) c.out.resize(chunk_size);
    while (c.n < chunk_size && produce(c.in[c.n])) ++c.n;
    return c.n > 0;
  };
  auto first = std::make_unique<Chunk>();
  if (!fill(*first)) return;
  // The calling thread does everything on one core, and for a stream of one
  // input (no thread to start for `traj summary one.json`).
  if (jobs <= 1 || (first->n == 1 && chunk_size > 1)) {
    Chunk& c = *first;
    do {
      for (std::size_t i = 0; i < c.n; ++i) work(c.in[i], c.out[i]);
      for (std::size_t i = 0; i < c.n; ++i) consume(c.out[i]);
    } while (fill(c));
    return;
  }
  const std::size_t max_in_flight = 4 * jobs;
  std::mutex mu;
  std::condition_variable work_ready, chunk_done;
  std::deque<Chunk*> queue;                    // filled, waiting for a worker
  std::deque<std::unique_ptr<Chunk>> flight;   // in input order
  std::vector<std::unique_ptr<Chunk>> spare;
  bool stop = false;
  std::exception_ptr failure;

  auto worker = [&]() {
    for (;;) {
      Chunk* c = nullptr;
      {
        std::unique_lock lock(mu);
        work_ready.wait(lock, [&] { return stop || !queue.empty(); });
        if (stop) return;  // the end, or a failure elsewhere: leave the rest
        c = queue.front();
        queue.pop_front();
      }
      try {
        for (std::size_t i = 0; i < c->n; ++i) work(c->in[i], c->out[i]);
      } catch (...) {
        std::lock_guard lock(mu);
        if (!failure) failure = std::current_exception();
      }
      {
        std::lock_guard lock(mu);
        c->done = true;
      }
      chunk_done.notify_all();
    }
  };
  std::vector<std::thread> threads;
  auto shutdown = [&]() {
    {
      std::lock_guard lock(mu);
      stop = true;
    }
    work_ready.notify_all();
    for (std::thread& t : threads) t.join();
    threads.clear();
  };
  try {
    for (unsigned i = 0; i < jobs; ++i) threads.emplace_back(worker);
    // Consumes the oldest chunk once it is done.
    auto drain_front = [&]() {
      Chunk* front = flight.front().get();
      {
        std::unique_lock lock(mu);
        chunk_done.wait(lock, [&] { return front->done || failure; });
        if (failure) std::rethrow_exception(failure);
      }
      for (std::size_t i = 0; i < front->n; ++i) consume(front->out[i]);
      spare.push_back(std::move(flight.front()));
      flight.pop_front();
    };
    for (;;) {
      if (flight.size() >= max_in_flight) drain_front();
      std::unique_ptr<Chunk> c;
      if (first) {
        c = std::move(first);  // filled above
      } else {
        if (spare.empty()) {
          c = std::make_unique<Chunk>();
        } else {
          c = std::move(spare.back());
          spare.pop_back();
        }
        if (!fill(*c)) break;
      }
      {
        std::lock_guard lock(mu);
        queue.push_back(c.get());
      }
      work_ready.notify_one();
      flight.push_back(std::move(c));
      // Write what is ready without waiting, so output keeps flowing.
      while (!flight.empty()) {
        bool ready;
        {
          std::lock_guard lock(mu);
          ready = flight.front()->done;
        }
        if (!ready) break;
        drain_front();
      }
    }
    while (!flight.empty()) drain_front();
  } catch (...) {
    shutdown();
    throw;
  }
  shutdown();
}

}  // namespace traj::cli
