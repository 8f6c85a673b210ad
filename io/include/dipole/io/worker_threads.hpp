#pragma once
// Worker threads that start on a CPU of their own.
//
// The kernel these apps were measured on (Linux 6.18, a 2-core VM) queues a new thread on its
// creator's CPU; while the creator keeps running, the two share that CPU until a load balance
// moves one of them. In bench/thread_start.cpp, with the other CPU idle before each round, the
// new thread ran 11.8 ms on its creator's CPU, and 8 ms of work on each of two threads took
// 14.3 ms (docs/benchmarks/2026-12-16.md): most of the parallel part of a 20 ms run. So each
// worker is created bound to one allowed CPU other than its creator's
// (pthread_attr_setaffinity_np), and its first act is to allow itself again every CPU its
// creator may use: the binding places its start, it does not pin it. Where that is not
// available (not glibc, one allowed CPU, an unknown current CPU) or is refused, the threads
// start wherever the system puts them.

#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <cstddef>
#include <thread>
#include <vector>

namespace dipole::io {

/// Runs body() once on each of up to `count` new threads, started at construction; join(), or the
/// destructor, waits for them. If a thread cannot be created, fewer run (started(), before
/// join(), says how many); the caller's own share of the work must not depend on their number.
/// `body` must outlive the threads.
template <class Body>
class worker_threads {
 public:
  worker_threads(int count, const Body& body) : body_(body) {
    threads_.reserve(count > 0 ? std::size_t(count) : 0);
    std::vector<int> start_cpus = other_cpus();
    for (int i = 0; i < count; ++i) {
      pthread_t t;
      int err = -1;
#ifdef __GLIBC__
      if (!start_cpus.empty()) {
        pthread_attr_t attr;
        if (pthread_attr_init(&attr) == 0) {
          cpu_set_t one;
          CPU_ZERO(&one);
          CPU_SET(std::size_t(start_cpus[std::size_t(i) % start_cpus.size()]), &one);
          if (pthread_attr_setaffinity_np(&attr, sizeof one, &one) == 0)
            err = pthread_create(&t, &attr, &run, this);  // fails if the binding is refused
          pthread_attr_destroy(&attr);
        }
      }
#endif
      if (err != 0) err = pthread_create(&t, nullptr, &run, this);  // unplaced, then
      if (err != 0) break;
      threads_.push_back(t);
    }
  }
  worker_threads(int, const Body&&) = delete;  // the threads would outlive a temporary body
  worker_threads(const worker_threads&) = delete;
  worker_threads& operator=(const worker_threads&) = delete;
  ~worker_threads() { join(); }

  int started() const noexcept { return int(threads_.size()); }

  void join() noexcept {
    for (pthread_t t : threads_) pthread_join(t, nullptr);
    threads_.clear();
  }

 private:
  /// The CPUs the calling thread may use, less the one it is on; empty when there is no other or
  /// that one is unknown.
  std::vector<int> other_cpus() {
    std::vector<int> cpus;
#ifdef __GLIBC__
    CPU_ZERO(&allowed_);
    has_allowed_ = sched_getaffinity(0, sizeof allowed_, &allowed_) == 0;
    const int self = sched_getcpu();
    if (!has_allowed_ || self < 0) return cpus;
    for (int c = 0; c < CPU_SETSIZE; ++c)
      if (c != self && CPU_ISSET(std::size_t(c), &allowed_)) cpus.push_back(c);
#endif
    return cpus;
  }

  static void* run(void* self) {
    auto* w = static_cast<worker_threads*>(self);
#ifdef __GLIBC__
    if (w->has_allowed_) pthread_setaffinity_np(pthread_self(), sizeof w->allowed_, &w->allowed_);
#endif
    w->body_();
    return nullptr;
  }

  const Body& body_;
  std::vector<pthread_t> threads_;
#ifdef __GLIBC__
  cpu_set_t allowed_;
  bool has_allowed_ = false;
#endif
};

/// The threads a run uses when --threads is not given: the machine's cores, at most 8 (more
/// only wait on the one output file).
inline int default_thread_count() {
  return int(std::clamp(std::thread::hardware_concurrency(), 1u, 8u));
}

}  // namespace dipole::io
