// Figure 3: CSV rows per second of dipole-csv's writer (dipole/io/row_stream.hpp over
// dipole/io/csv_writer.hpp, fed by the app's own rows, dipole/orbit_rows.hpp, a chunk at a time) against
// the formatting limit: std::to_chars of the same numbers into memory, with no field evaluation
// and no I/O.
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <unistd.h>

#include <charconv>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "dipole/dipole.hpp"
#include "dipole/io/csv_writer.hpp"
#include "dipole/io/field_rows.hpp"
#include "dipole/io/row_stream.hpp"
#include "dipole/io/shortest_double.hpp"

namespace {
using namespace dipole;

constexpr std::int64_t rows = constants::report_samples;
constexpr std::size_t columns = 7;  // t_s, Hx_T, Hy_T, Hz_T, Hx0, Hy0, Hz0
const double dt = double(constants::report_dt_s);

// dipole-csv's rows for the report's run (orbit frame, no rate), through the app's own classes.
struct app_rows {
  dipole::dipole_rows dipole{report_case<double>(), dipole::orbit_row_frame::orbit, false};
  dipole::run_rows run{dipole, nullptr, 0.0, dt, 0};  // refers to `dipole`: not copyable
  app_rows() = default;
  app_rows(const app_rows&) = delete;
  app_rows& operator=(const app_rows&) = delete;
  // As dipole-csv hands them to the row stream: a chunk of rows, max_row_values apart.
  void operator()(std::int64_t k0, std::size_t n, double* values) const noexcept {
    run.fill(k0, n, values, io::max_row_values);
  }
};

struct dev_null {
  int fd = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
  dev_null() = default;
  dev_null(const dev_null&) = delete;
  dev_null& operator=(const dev_null&) = delete;
  ~dev_null() { ::close(fd); }
};

void set_rows(benchmark::State& state) {
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * rows);
}

// The limit: the rows' numbers computed beforehand; each iteration only formats them, with
// the writer's separators, into a buffer of the writer's size (1 MiB) that is reused when full.
// `format(p, end, v)` writes v at p and returns the end: std::to_chars, or format_shortest.
template <class Format>
void format_rows(benchmark::State& state, Format format) {
  std::vector<double> values(std::size_t(rows) * columns);
  const app_rows source;
  for (std::int64_t k = 0; k < rows; ++k)
    source.run.fill(k, 1, values.data() + std::size_t(k) * columns, columns);
  std::vector<char> buf(std::size_t(1) << 20);
  char* const begin = buf.data();
  char* const end = begin + buf.size();
  const std::size_t row_max = columns * (io::csv_writer::max_number_chars + 1);
  for (auto _ : state) {
    char* p = begin;
    const double* v = values.data();
    for (std::int64_t k = 0; k < rows; ++k, v += columns) {
      if (std::size_t(end - p) < row_max) {
        benchmark::DoNotOptimize(begin);
        benchmark::ClobberMemory();
        p = begin;
      }
      for (std::size_t c = 0; c < columns; ++c) {
        if (c) *p++ = ',';
        p = format(p, end, v[c]);
      }
      *p++ = '\n';
    }
    benchmark::DoNotOptimize(p);
    benchmark::ClobberMemory();
  }
  set_rows(state);
}

void csv_format_limit(benchmark::State& state) {
  format_rows(state, [](char* p, char* end, double v) { return std::to_chars(p, end, v).ptr; });
  state.SetLabel("");
}

// The same rows through dipole/io/shortest_double.hpp's format_shortest (the same bytes, checked by
// tests/test_shortest_double.cpp and bench/check_shortest.cpp), against std::to_chars.
void csv_format_shortest(benchmark::State& state) {
  format_rows(state, [](char* p, char*, double v) { return io::format_shortest(p, v); });
  state.SetLabel("vs=csv/format_limit/54000");
}

// The whole writer, one thread, as dipole-csv runs it: rows computed by the scalar model a chunk
// at a time and formatted, written to /dev/null in write(2) calls of a row_stream block.
void csv_writer_app(benchmark::State& state) {
  const dev_null out;
  const app_rows fill;
  for (auto _ : state) {
    const int err = io::stream_csv_rows(out.fd, rows, columns, 1, fill, [](std::int64_t) {});
    if (err) state.SkipWithError("write to /dev/null failed");
  }
  set_rows(state);
  // Against std::to_chars alone, and against its own formatter alone (the limit it can reach).
  state.SetLabel("vs=csv/format_limit/54000,csv/format_shortest/54000");
}

// The same writer fed from orbit_field_batch blocks instead of one field_O call per row.
void csv_writer_batch(benchmark::State& state) {
  const dev_null out;
  const orbit_params<double> p = report_case<double>();
  for (auto _ : state) {
    io::csv_writer w(out.fd);
    const orbit_field_batch<double> b(p, 0.0, dt);
    bool ok = true;
    b.stream(0, std::size_t(rows), batch_output::time | batch_output::unit,
             [&](const field_block<double>& blk) {
               for (std::size_t j = 0; j < blk.size; ++j) {
                 const double row[columns] = {blk.t_s[j], blk.Hx_T[j], blk.Hy_T[j], blk.Hz_T[j],
                                              blk.ux[j],  blk.uy[j],   blk.uz[j]};
                 ok = w.row(row, columns) && ok;
               }
             });
    if (!(ok && w.flush())) state.SkipWithError("write to /dev/null failed");
  }
  set_rows(state);
  state.SetLabel("vs=csv/format_limit/54000,csv/format_shortest/54000,csv/writer/54000");
}
}  // namespace

BENCHMARK(csv_format_limit)->Name("csv/format_limit/54000")->Unit(benchmark::kMillisecond);
BENCHMARK(csv_format_shortest)->Name("csv/format_shortest/54000")->Unit(benchmark::kMillisecond);
BENCHMARK(csv_writer_app)->Name("csv/writer/54000")->Unit(benchmark::kMillisecond);
BENCHMARK(csv_writer_batch)->Name("csv/writer_batch/54000")->Unit(benchmark::kMillisecond);
