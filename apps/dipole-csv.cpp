// dipole-csv: streams the orbit-frame dipole field as CSV, in constant memory.
//
// Exit status: 0 on success; 1 on an output error (a full disk, an unwritable path), with a
// message; 2 on bad arguments, with a one-line message; 141 (128 + SIGPIPE), silently, when the
// reader of standard output goes away (`dipole-csv | head`), as seq or cat do.

#include <signal.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <thread>

#include "dipole/dipole.hpp"
#include "dipole/io/compare_report.hpp"
#include "dipole/io/csv_cli.hpp"
#include "dipole/io/csv_writer.hpp"
#include "dipole/io/field_rows.hpp"
#include "dipole/io/npy_writer.hpp"
#include "dipole/io/output_target.hpp"
#include "dipole/io/row_stream.hpp"
#include "dipole/io/sh_coefficient_file.hpp"
#include "dipole/io/usage.hpp"

namespace {

// What --help says around the flag table (usage.hpp lists the flags from csv_flags()).
dipole::io::app_info csv_app_info() {
  dipole::io::app_info info;
  info.program = "dipole-csv";
  info.synopsis = "[options]";
  info.about =
      R"(Writes the geomagnetic field along a circular orbit, by default in the orbit frame (x along
the velocity, y the negative orbit normal, z toward nadir), from the report's tilted-dipole
model, corrected (docs/differences-from-report.md), or from IGRF-14 or WMM2025. Defaults are the
report's run: n = 20, 54000 samples, dt = 0.1 s.

With --format npy the same columns are the float64 fields of a NumPy .npy file
(np.load(f)["Hx_T"]); the values are the CSV's, bit for bit.

Columns: t_s (s), Hx_T, Hy_T, Hz_T (tesla), Hx0, Hy0, Hz0 (unit vector, dimensionless);
other frames add the frame to each name (Hx_ECI_T ...); --rate adds dHx_dt_T_s ... (T/s).
)";
  info.about += "\nBuilt-in models: " + dipole::io::built_in_models_text() +
                ";\nany other from a coefficient file (--model-file: a WMM .COF, an IAGA IGRF "
                "table or an\nSHC file).\n";
  info.epilogue =
      R"(Examples:
  dipole-csv -o field.csv
  dipole-csv --n 0 --samples 10 --dt 60
  dipole-csv --inclination-deg 51.6 --altitude-km 420 --samples 5400 --dt 1 | head
  dipole-csv --model igrf --epoch 2025.5 --frame ecef --rate -o igrf.csv
  dipole-csv --samples 10000000 --format npy -o field.npy
  dipole-csv --compare
  dipole-csv --samples 400 --first-index 600 --no-header   (rows 600-999 of a 1000-row run)

Exit status: 0 ok; 1 output error; 2 bad arguments; 141 when the reader of stdout closes early.
)";
  info.version = std::string("dipole-csv ") + dipole::version_string;
  return info;
}

double monotonic_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

// Progress on stderr, only when it is a terminal and the run has taken over a second.
class progress_meter {
 public:
  explicit progress_meter(std::int64_t total)
      : total_(total), enabled_(isatty(STDERR_FILENO) == 1), start_(monotonic_seconds()) {}
  void update(std::int64_t done) {
    if (!enabled_) return;
    const double now = monotonic_seconds();
    if (now - start_ < 1.0 || now - last_ < 0.25) return;
    last_ = now;
    shown_ = true;
    std::fprintf(stderr, "\rdipole-csv: %3d%% (%lld of %lld rows)",
                 int(100.0 * double(done) / double(total_)), static_cast<long long>(done),
                 static_cast<long long>(total_));
  }
  void finish() {
    if (shown_) std::fprintf(stderr, "\r\033[K");
  }

 private:
  std::int64_t total_;
  bool enabled_;
  double start_;
  double last_ = 0;
  bool shown_ = false;
};

int report_output_error(dipole::io::output_target& out, int err) {
  return dipole::io::abandon_after_write_error("dipole-csv", out, err);
}

// --compare: the flags' dipole and the model's own dipole of the epoch, against the model
// (igrf_model of a built-in set or a file that fits it, else the run-time sh_model).
template <class Model>
int run_compare(const dipole::io::csv_request& opt, const dipole::orbit_params<double>& params,
                const Model& model, const dipole::igrf_coefficient_set& set,
                dipole::io::output_target& out) {
  using namespace dipole;
  const epoch_dipole_result<double> own = make_epoch_dipole<double>(model.decimal_year(), set);
  io::compared_dipole rows[2] = {
      {opt.moment_Wbm || opt.tilt_rad || opt.pole_lon_rad ? "the flags' dipole"
                                                          : "the report's dipole",
       params,
       {}},
      {std::string(set.display_name) + " dipole of the epoch", own.value.apply_to(params), {}}};
  std::string error;
  // One pass computes the statistics and, with --compare-series, the per-sample file.
  io::output_target series;
  if (!opt.compare_series.empty() && !series.open(opt.compare_series, error)) {
    out.abandon();
    std::fprintf(stderr, "dipole-csv: %s\n", error.c_str());
    return 1;
  }
  const int series_fd = opt.compare_series.empty() ? -1 : series.fd();
  const int err = io::compare_dipoles(model, opt.t0_s, opt.dt_s, opt.samples, rows, 2, series_fd);
  if (err) {
    out.abandon();
    return report_output_error(series, err);
  }
  const std::string table =
      io::compare_table(params, model, opt.t0_s, opt.dt_s, opt.samples, rows, 2, set.display_name);
  io::csv_writer w(out.fd(), table.size() + 1);
  w.text(table);
  if (!w.flush()) {
    if (series_fd >= 0) series.abandon();
    return report_output_error(out, w.error());
  }
  if (series_fd >= 0 && !series.commit(error, opt.sync)) {
    out.abandon();
    std::fprintf(stderr, "dipole-csv: %s\n", error.c_str());
    return 1;
  }
  if (!out.commit(error, opt.sync)) {
    std::fprintf(stderr, "dipole-csv: %s\n", error.c_str());
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace dipole;
  // EPIPE is handled where it happens: quiet, with the documented status.
  ::signal(SIGPIPE, SIG_IGN);

  const io::app_info info = csv_app_info();
  // Flags -> the request, validated (each message names the flag).
  io::csv_request opt;
  {
    const io::parse_outcome parsed = io::parse_csv_args(argc, argv, opt);
    io::csv_request defaults;  // --help shows the defaults, whatever came before it
    const int status = io::finish_parse(parsed, info, io::csv_flags(defaults));
    if (status >= 0) return status;
  }
  const orbit_params<double> params = io::orbit_params_of(opt);
  std::string error;

  // --model-file: the model is the file's (read whole, checked, before any output).
  // --model wmmhr (--compare-model wmmhr): the built-in set of degree 133 takes the same
  // run-time path, from a copy of its table.
  sh_coefficient_table table;
  const io::model_kind kind =
      opt.compare ? opt.compare_model.value_or(io::model_kind::igrf) : opt.model;
  const bool wmmhr = kind == io::model_kind::wmmhr;
  const bool from_file = !opt.model_file.empty() || wmmhr;
  if (from_file) {
    if (wmmhr) {
      sh_table_result t = make_sh_coefficient_table(io::csv_model_set(opt));
      if (!t.ok())
        return io::usage_error(info, std::string(opt.compare ? "--compare-model" : "--model") +
                                         " wmmhr: " + to_string(t.error.problem));
      table = std::move(t.value);
    } else if (!io::read_sh_coefficient_file(opt.model_file, table, error)) {
      return io::usage_error(info, error);
    }
    if (const std::string e = io::csv_model_file_error(opt, table.set()); !e.empty())
      return io::usage_error(info, e);
  }
  // A file's model of degree > 13 (or more epochs than IGRF-14's): the run-time model.
  const bool file_sh = from_file && !io::csv_model_file_fits(table.set());

  // The IGRF model, when one is needed: built once, for the whole run.
  const igrf_coefficient_set& set = from_file ? table.set() : io::csv_model_set(opt);
  const double epoch = opt.epoch_year.value_or(set.default_epoch_year);
  const int max_degree = opt.max_degree ? *opt.max_degree
                         : from_file    ? std::min(set.max_degree, sh_max_degree<double>)
                                        : io::csv_max_degree(opt);
  // The gradient's weights only for --rate (dB/dt = G v; the field alone is a 9 KB model).
  igrf_derivative_model<double> igrf_d;
  const igrf_model<double>& igrf = igrf_d.model();
  sh_model<double> file_model;
  // The spherical-harmonic rows.
  const bool use_igrf = opt.model != io::model_kind::dipole || (from_file && !opt.compare);
  if (file_sh) {
    const igrf_status st = file_model.rebuild(epoch, max_degree, set);
    if (!st.ok())
      return io::usage_error(info, "--model-file " + opt.model_file + ": " + to_string(st.problem) +
                                       " at the epoch " + io::shortest(epoch));
  } else if (use_igrf || opt.compare) {
    const igrf_status st =
        igrf_d.rebuild(epoch, max_degree, set, {false, opt.rate && use_igrf && !opt.compare});
    if (!st.ok()) {
      const igrf_year_range years = allowed_years(set);
      return io::usage_error(info, "--epoch " + io::shortest(epoch) + ": " + to_string(st.problem) +
                                       "; allowed: [" + io::shortest(years.first_year) + ", " +
                                       io::shortest(years.last_year) + "] for " + set.display_name);
    }
  }
  if (opt.epoch_year &&
      check_igrf_request(static_cast<long double>(*opt.epoch_year), 1, set).extrapolation_warning)
    std::fprintf(stderr,
                 "dipole-csv: warning: --epoch %s is after %s: %s's secular variation "
                 "is extrapolated beyond the span it was made for\n",
                 io::shortest(*opt.epoch_year).c_str(), io::shortest(set.warn_after_year).c_str(),
                 set.display_name);

  io::output_target out;
  if (!out.open(opt.output, error)) {
    std::fprintf(stderr, "dipole-csv: %s\n", error.c_str());
    return 1;
  }
  if (opt.compare)
    return file_sh ? run_compare(opt, params, file_model, set, out)
                   : run_compare(opt, params, igrf, set, out);

  const dipole::orbit_row_frame frame = opt.frame;
  const std::string header = io::csv_header(frame, opt.rate);
  const dipole::dipole_rows dipole_rows(params, frame, opt.rate);
  const dipole::igrf_rows igrf_rows = file_sh
                                          ? dipole::igrf_rows(params, file_model, frame, opt.rate)
                                          : dipole::igrf_rows(params, igrf_d, frame, opt.rate);
  const std::size_t columns = dipole_rows.columns();
  const dipole::run_rows run(dipole_rows, use_igrf ? &igrf_rows : nullptr, opt.t0_s, opt.dt_s,
                             opt.first_index.value_or(0));
  // Rows in chunks: the IGRF rows' field from one vectorised synthesis per chunk.
  static_assert(io::rows_per_chunk <= dipole::igrf_rows::max_block);
  auto fill = [&run](std::int64_t k0, std::size_t n, double* rows) {
    run.fill(k0, n, rows, io::max_row_values);
  };
  const int threads = opt.threads ? *opt.threads : dipole::io::default_thread_count();
  progress_meter progress(opt.samples);
  auto show_progress = [&](std::int64_t done) { progress.update(done); };
  int write_error = 0;
  if (opt.format == io::table_format::npy) {
    // The CSV's column names, as float64 fields; the row count is known, so the header is
    // complete before the first record (and a pipe works as well as a file).
    io::npy_writer npy(out.fd(), io::npy_fields_of_csv_header(header), std::uint64_t(opt.samples));
    write_error = npy.begin();
    if (!write_error) {
      auto put = [&](const double* row, char* p) {
        for (std::size_t c = 0; c < columns; ++c) p = io::npy_put_float64(p, row[c]);
        return p;
      };
      write_error = io::stream_filled_rows(out.fd(), opt.samples, npy.row_bytes(), threads, fill,
                                           put, show_progress, out.writeback_policy());
    }
    if (!write_error) {
      npy.add_rows_written(std::uint64_t(opt.samples));
      write_error = npy.finish();
    }
  } else {
    if (!opt.no_header) {
      io::csv_writer head(out.fd(), header.size());
      head.text(header);
      if (!head.flush()) return report_output_error(out, head.error());
    }
    write_error = io::stream_csv_rows(out.fd(), opt.samples, columns, threads, fill, show_progress,
                                      out.writeback_policy());
  }
  progress.finish();
  if (write_error) return report_output_error(out, write_error);
  if (!out.commit(error, opt.sync)) {
    std::fprintf(stderr, "dipole-csv: %s\n", error.c_str());
    return 1;
  }
  return 0;
}
