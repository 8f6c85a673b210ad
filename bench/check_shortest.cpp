// check_shortest: format_shortest (dipole/io/shortest_double.hpp) against std::to_chars (libstdc++'s,
// Ryu-based: the oracle) over many more values than the unit test can afford
// (tests/test_shortest_double.cpp): N uniform random bit patterns and, optionally, every float
// widened to double (all 2^32 bit patterns), on 2 threads; and its digit count over every bit
// length. Prints the counts and the first mismatches with the double's bits, and exits 1 on any
// mismatch.
//
// Then the time per value of each, over the same values in the same run, one thread: the median
// of several passes, alternating the two, for uniform random bit patterns and for values of the
// ranges the apps print (field components, unit-vector components, times).
//
// Usage: check_shortest [--count N] [--seed S] [--all-floats] [--threads T] [--passes P]
//                       [--timing-values M]
#include <algorithm>
#include <atomic>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <initializer_list>
#include <mutex>
#include <random>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "dipole/io/shortest_double.hpp"

namespace {

std::uint64_t to_bits(double v) noexcept {
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}
double from_bits(std::uint64_t b) noexcept {
  double v;
  std::memcpy(&v, &b, sizeof v);
  return v;
}

constexpr std::size_t max_chars = 24;  // format_shortest's contract
constexpr std::size_t reported_max = 20;

// The mismatches of all threads: a count, and the first few in full.
class mismatches {
 public:
  void add(double v, std::string_view oracle, std::string_view ours) {
    count_.fetch_add(1, std::memory_order_relaxed);
    const std::lock_guard<std::mutex> lock(mutex_);
    if (first_.size() < reported_max)
      first_.push_back(hex(v) + "  std::to_chars \"" + std::string(oracle) +
                       "\"  format_shortest \"" + std::string(ours) + "\"");
  }
  std::uint64_t count() const noexcept { return count_.load(); }
  void print() const {
    for (const std::string& s : first_) std::printf("  mismatch: %s\n", s.c_str());
  }

 private:
  static std::string hex(double v) {
    char s[24];
    std::snprintf(s, sizeof s, "0x%016llx", static_cast<unsigned long long>(to_bits(v)));
    return s;
  }
  std::atomic<std::uint64_t> count_{0};
  std::mutex mutex_;
  std::vector<std::string> first_;
};

// One comparison: the bytes, and the 24-character bound.
inline void compare(double v, mismatches& bad) {
  char oracle[64], ours[64];
  const char* const oracle_end = std::to_chars(oracle, oracle + sizeof oracle, v).ptr;
  const char* const ours_end = dipole::io::format_shortest(ours, v);
  const auto n = std::size_t(oracle_end - oracle);
  const std::ptrdiff_t m = ours_end - ours;
  if (m >= 0 && std::size_t(m) == n && n <= max_chars && std::memcmp(oracle, ours, n) == 0) return;
  const std::size_t shown = (m < 0 || std::size_t(m) > sizeof ours) ? 0 : std::size_t(m);
  bad.add(v, std::string_view(oracle, n), std::string_view(ours, shown));
}

// Runs work(begin, end) over [0, total) in chunks taken by `threads` threads in turn.
template <class Work>
void parallel_chunks(std::uint64_t total, std::uint64_t chunk, unsigned threads, Work work) {
  std::atomic<std::uint64_t> next{0};
  auto run = [&] {
    for (;;) {
      const std::uint64_t begin = next.fetch_add(chunk);
      if (begin >= total) return;
      work(begin, std::min(total, begin + chunk));
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(run);
  run();
  for (std::thread& t : pool) t.join();
}

// Random bit patterns: chunk c of 2^24 values comes from mt19937_64 seeded with (seed, c), so
// the values do not depend on the number of threads.
constexpr std::uint64_t random_chunk = std::uint64_t(1) << 24;
void check_random(std::uint64_t count, std::uint64_t seed, unsigned threads, mismatches& bad) {
  parallel_chunks(count, random_chunk, threads, [&](std::uint64_t begin, std::uint64_t end) {
    std::seed_seq s{std::uint32_t(seed), std::uint32_t(seed >> 32), std::uint32_t(begin >> 24),
                    std::uint32_t(begin >> 56)};
    std::mt19937_64 rng(s);
    for (std::uint64_t i = begin; i < end; ++i) compare(from_bits(rng()), bad);
  });
}

// Every float, widened to double: few digits, every float exponent.
void check_all_floats(unsigned threads, mismatches& bad) {
  parallel_chunks(std::uint64_t(1) << 32, random_chunk, threads,
                  [&](std::uint64_t begin, std::uint64_t end) {
                    for (std::uint64_t i = begin; i < end; ++i) {
                      const auto b = std::uint32_t(i);
                      float f;
                      std::memcpy(&f, &b, sizeof f);
                      compare(static_cast<double>(f), bad);
                    }
                  });
}

// decimal_length, the digit count under format_shortest, at every bit length and on both sides
// of every power of ten (write_8_digits is checked for every input by test_shortest_digits).
// Returns the number of wrong results (the first printed).
std::uint64_t check_decimal_length() {
  std::uint64_t wrong = 0;
  auto length_wrong = [&](std::uint64_t d) {
    if (d == 0 || d >= 100000000000000000) return;  // 0 < d < 10^17
    const int want = int(std::to_string(d).size());
    const int got = dipole::io::detail::decimal_length(d);
    if (got != want && wrong++ == 0)
      std::printf("  decimal_length(%llu) = %d, not %d\n", static_cast<unsigned long long>(d), got,
                  want);
  };
  for (int j = 0; j < 57; ++j)
    for (std::uint64_t d : {std::uint64_t(1) << j, (std::uint64_t(1) << j) - 1,
                            (std::uint64_t(1) << j) + 1, (std::uint64_t(2) << j) - 2})
      length_wrong(d);
  for (std::uint64_t p = 1; p <= 100000000000000000; p *= 10)
    for (std::uint64_t d : {p - 1, p, p + 1}) length_wrong(d);
  return wrong;
}

// The time of one pass of `format` over `values` into a buffer of the CSV writer's size
// (1 MiB), reused when full, as bench/bench_csv.cpp's csv/format_limit does.
template <class Format>
double pass_ns_per_value(const std::vector<double>& values, std::vector<char>& buf,
                         std::uint64_t& sink, Format format) {
  char* const begin = buf.data();
  char* const end = begin + buf.size();
  char* p = begin;
  const auto t0 = std::chrono::steady_clock::now();
  for (double v : values) {
    if (std::size_t(end - p) < max_chars + 1) {
      sink += std::uint64_t(p - begin) + std::uint64_t(begin[0]);
      p = begin;
    }
    p = format(p, end, v);
    *p++ = ',';
  }
  const auto t1 = std::chrono::steady_clock::now();
  sink += std::uint64_t(p - begin);
  return std::chrono::duration<double, std::nano>(t1 - t0).count() / double(values.size());
}

double median(std::vector<double> x) {
  std::sort(x.begin(), x.end());
  const std::size_t n = x.size();
  return n % 2 ? x[n / 2] : 0.5 * (x[n / 2 - 1] + x[n / 2]);
}

void time_both(const char* name, const std::vector<double>& values, unsigned passes) {
  std::vector<char> buf(std::size_t(1) << 20);
  std::uint64_t sink = 0;
  std::vector<double> ours, oracle;
  for (unsigned i = 0; i < passes; ++i) {
    ours.push_back(pass_ns_per_value(values, buf, sink, [](char* p, char*, double v) noexcept {
      return dipole::io::format_shortest(p, v);
    }));
    oracle.push_back(pass_ns_per_value(
        values, buf, sink,
        [](char* p, char* end, double v) noexcept { return std::to_chars(p, end, v).ptr; }));
  }
  const double a = median(ours), b = median(oracle);
  std::printf(
      "time %-18s format_shortest %6.2f ns/value  std::to_chars %6.2f ns/value  ratio %.3f"
      "  (%zu values, median of %u passes; checksum %llu)\n",
      name, a, b, a / b, values.size(), passes, static_cast<unsigned long long>(sink % 997));
}

[[noreturn]] void bad_flag(const std::string& flag, const char* value, const char* allowed) {
  std::fprintf(stderr, "check_shortest: %s '%s' is not allowed: %s\n", flag.c_str(),
               value ? value : "", allowed);
  std::exit(2);
}

std::uint64_t parse_count(const std::string& flag, const char* value, std::uint64_t lo,
                          std::uint64_t hi) {
  std::uint64_t n = 0;
  const char* const end = value ? value + std::strlen(value) : nullptr;
  const auto r = value ? std::from_chars(value, end, n) : std::from_chars_result{nullptr, {}};
  if (!value || r.ec != std::errc() || r.ptr != end || n < lo || n > hi) {
    const std::string allowed =
        "an integer from " + std::to_string(lo) + " to " + std::to_string(hi);
    bad_flag(flag, value, allowed.c_str());
  }
  return n;
}

}  // namespace

int main(int argc, char** argv) {
  std::uint64_t count = 1000000000, seed = 20260101, timing_values = std::uint64_t(1) << 20;
  unsigned threads = 2, passes = 9;
  bool all_floats = false;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    const char* value = i + 1 < argc ? argv[i + 1] : nullptr;
    if (flag == "--all-floats") {
      all_floats = true;
      continue;
    }
    if (flag == "--count") {
      count = parse_count(flag, value, 0, std::uint64_t(1) << 62);
    } else if (flag == "--seed") {
      seed = parse_count(flag, value, 0, ~std::uint64_t(0));
    } else if (flag == "--threads") {
      threads = unsigned(parse_count(flag, value, 1, 64));
    } else if (flag == "--passes") {
      passes = unsigned(parse_count(flag, value, 1, 1000));
    } else if (flag == "--timing-values") {
      timing_values = parse_count(flag, value, 1, std::uint64_t(1) << 28);
    } else {
      bad_flag("argument", argv[i],
               "--count N, --seed S, --all-floats, --threads T, --passes P, --timing-values M");
    }
    ++i;
  }

  mismatches bad;
  const auto t0 = std::chrono::steady_clock::now();
  check_random(count, seed, threads, bad);
  const auto t1 = std::chrono::steady_clock::now();
  std::printf(
      "random bit patterns: %llu checked (seed %llu, %u threads, %.1f s), %llu mismatches\n",
      static_cast<unsigned long long>(count), static_cast<unsigned long long>(seed), threads,
      std::chrono::duration<double>(t1 - t0).count(), static_cast<unsigned long long>(bad.count()));
  std::fflush(stdout);
  if (all_floats) {
    const std::uint64_t before = bad.count();
    check_all_floats(threads, bad);
    const auto t2 = std::chrono::steady_clock::now();
    std::printf("every float as double: 4294967296 checked (%.1f s), %llu mismatches\n",
                std::chrono::duration<double>(t2 - t1).count(),
                static_cast<unsigned long long>(bad.count() - before));
  }
  bad.print();
  const std::uint64_t digits_wrong = check_decimal_length();
  std::printf("decimal_length at every bit length and power of ten: %llu wrong\n",
              static_cast<unsigned long long>(digits_wrong));
  std::fflush(stdout);

  // The timing sets: uniform bit patterns (finite and not), and the apps' ranges.
  std::mt19937_64 rng(seed ^ 0x7157);
  std::vector<double> uniform, app;
  uniform.reserve(timing_values);
  app.reserve(timing_values);
  std::uniform_real_distribution<double> log_tesla(-9.0, -3.0), component(-1.0, 1.0);
  std::uniform_int_distribution<std::int64_t> tenth(0, 100000000);
  for (std::uint64_t i = 0; i < timing_values; ++i) {
    uniform.push_back(from_bits(rng()));
    switch (i % 3) {
      case 0: app.push_back(std::pow(10.0, log_tesla(rng)) * ((rng() & 1) ? 1.0 : -1.0)); break;
      case 1: app.push_back(component(rng)); break;
      default: app.push_back(double(tenth(rng)) * 0.1); break;
    }
  }
  time_both("uniform-bits", uniform, passes);
  time_both("app-ranges", app, passes);
  return bad.count() || digits_wrong ? 1 : 0;
}
