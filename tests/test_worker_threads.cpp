// dipole/io/worker_threads.hpp: every worker runs its body once, and once running may use every CPU
// the process may use: its binding to another CPU than its creator's places its start only.
#include <sched.h>

#include <atomic>
#include <initializer_list>
#include <mutex>
#include <thread>
#include <vector>

#include "dipole/io/worker_threads.hpp"
#include "support/catch.hpp"

using dipole::io::worker_threads;

TEST_CASE("worker_threads runs the body once on each thread, and join waits for them",
          "[threads]") {
  for (const int count : {0, 1, 3, 2 * int(std::thread::hardware_concurrency()) + 1}) {
    std::atomic<int> runs{0};
    auto body = [&runs] { runs.fetch_add(1); };
    CAPTURE(count);
    worker_threads<decltype(body)> pool(count, body);
    CHECK(pool.started() == count);  // nothing here stops a thread from being created
    pool.join();
    CHECK(runs.load() == count);
    CHECK(pool.started() == 0);
  }
}

#ifdef __linux__
TEST_CASE("a started worker may run on every CPU the process may use", "[threads]") {
  cpu_set_t allowed;
  REQUIRE(sched_getaffinity(0, sizeof allowed, &allowed) == 0);
  std::mutex m;
  std::vector<bool> same_mask;
  auto body = [&] {
    cpu_set_t mine;
    const bool got = sched_getaffinity(0, sizeof mine, &mine) == 0;
    const std::lock_guard<std::mutex> lock(m);
    same_mask.push_back(got && CPU_EQUAL(&mine, &allowed));
  };
  { worker_threads<decltype(body)> pool(4, body); }  // the destructor joins
  REQUIRE(same_mask.size() == 4);
  for (const bool same : same_mask) CHECK(same);
}
#endif
