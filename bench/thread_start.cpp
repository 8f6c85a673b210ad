// How soon a second thread really runs beside its creator: the creator and one new thread each
// do the same fixed work (5 to 10 ms, calibrated) after the process has been idle for a while, as the row
// stream's threads do in a short run. Started with std::thread, the kernel queues the new thread
// on its creator's CPU and the two share it until a load balance moves one; started by
// dipole/io/worker_threads.hpp, it begins on another CPU. Prints, for each, the median over the
// rounds (interleaved) of the time until both are done, of when the new thread first ran, and
// of how long it ran on its creator's CPU, against the work's time on one thread alone.
//
// usage: thread_start [--rounds N] [--idle-ms M]   (defaults 40 rounds, 20 ms idle before each)
#include <sched.h>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <thread>
#include <type_traits>
#include <vector>

#include "dipole/io/worker_threads.hpp"

namespace {

using clock_type = std::chrono::steady_clock;

double ms_since(clock_type::time_point t0) {
  return std::chrono::duration<double, std::milli>(clock_type::now() - t0).count();
}

// A dependent chain of multiplications: the same time on any CPU, no memory traffic.
volatile double sink;
void work(long steps) {
  double x = 1.0;
  for (long k = 0; k < steps; ++k) x = x * 1.0000001 + 1e-12;
  sink = x;
}

struct round_result {
  double both_done_ms, first_ran_ms, shared_ms;
};

// The new thread's work in 50 slices, each noting its CPU, so that the time it spent on its
// creator's CPU is known.
template <class Start>
round_result one_round(long steps, const Start& start) {
  constexpr int slices = 50;
  std::atomic<double> first_ran{-1.0};
  std::vector<int> cpu(slices, -1);
  std::vector<double> at(slices, 0.0);
  int creator_cpu = -1;
  const auto t0 = clock_type::now();
  auto body = [&] {
    first_ran = ms_since(t0);
    for (int s = 0; s < slices; ++s) {
      work(steps / slices);
      cpu[std::size_t(s)] = sched_getcpu();
      at[std::size_t(s)] = ms_since(t0);
    }
  };
  creator_cpu = sched_getcpu();
  start(body, [&] { work(steps); });
  const double both = ms_since(t0);
  double shared = 0.0, prev = first_ran.load();
  for (int s = 0; s < slices; ++s) {
    if (cpu[std::size_t(s)] == creator_cpu) shared += at[std::size_t(s)] - prev;
    prev = at[std::size_t(s)];
  }
  return {both, first_ran.load(), shared};
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  int rounds = 40, idle_ms = 20;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a != "--rounds" && a != "--idle-ms") {
      std::fprintf(stderr,
                   "thread_start: unknown argument '%s'; allowed: --rounds N, --idle-ms M\n",
                   a.c_str());
      return 2;
    }
    if (i + 1 == argc) {
      std::fprintf(stderr, "thread_start: %s needs a value: an integer in [1, 1000]\n", a.c_str());
      return 2;
    }
    const char* text = argv[++i];
    int v = 0;
    const char* end = text + std::strlen(text);
    const auto [ptr, ec] = std::from_chars(text, end, v);
    if (ec != std::errc() || ptr != end || v < 1 || v > 1000) {
      std::fprintf(stderr, "thread_start: %s '%s': allowed: an integer in [1, 1000]\n", a.c_str(),
                   text);
      return 2;
    }
    (a == "--rounds" ? rounds : idle_ms) = v;
  }
  // Steps for ~5 ms of work on one thread.
  long steps = 1000000;
  for (;;) {
    const auto t0 = clock_type::now();
    work(steps);
    if (ms_since(t0) >= 5.0) break;
    steps *= 2;
  }
  std::vector<double> alone;
  std::vector<round_result> plain, placed;
  for (int r = 0; r < rounds; ++r) {
    std::this_thread::sleep_for(std::chrono::milliseconds(idle_ms));
    const auto t0 = clock_type::now();
    work(steps);
    alone.push_back(ms_since(t0));
    std::this_thread::sleep_for(std::chrono::milliseconds(idle_ms));
    plain.push_back(one_round(steps, [](auto& body, auto creator) {
      std::thread t(body);
      creator();
      t.join();
    }));
    std::this_thread::sleep_for(std::chrono::milliseconds(idle_ms));
    placed.push_back(one_round(steps, [](auto& body, auto creator) {
      dipole::io::worker_threads<std::remove_reference_t<decltype(body)>> pool(1, body);
      creator();
      pool.join();
    }));
  }
  auto column = [](const std::vector<round_result>& v, double round_result::*f) {
    std::vector<double> x;
    for (const auto& r : v) x.push_back(r.*f);
    return median(x);
  };
  std::printf("%d rounds, %d ms idle before each; the work alone: %.2f ms (median)\n", rounds,
              idle_ms, median(alone));
  std::printf("| start | both done | the new thread first ran | ran on its creator's CPU |\n");
  std::printf("|---|---:|---:|---:|\n");
  for (const auto& [name, v] :
       {std::pair<const char*, const std::vector<round_result>*>{"std::thread", &plain},
        {"worker_threads", &placed}})
    std::printf("| %s | %.2f ms (%.2fx the work alone) | %.2f ms | %.2f ms |\n", name,
                column(*v, &round_result::both_done_ms),
                column(*v, &round_result::both_done_ms) / median(alone),
                column(*v, &round_result::first_ran_ms), column(*v, &round_result::shared_ms));
  return 0;
}
