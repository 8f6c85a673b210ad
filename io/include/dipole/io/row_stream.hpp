#pragma once
// Streams rows k = 0 .. N-1 to a file descriptor, encoded on one thread or several (as CSV, or
// as any fixed-bound byte encoding such as .npy records). Rows are encoded in blocks; blocks are
// claimed in order by whichever thread is free and written strictly in order, so the bytes are
// identical to the one-thread path whatever the thread count.
//
// Why it is shaped so (a 54 000-row run lasts ~20 ms): the calling thread is one of the
// workers, so --threads 2 starts one thread, not two; blocks are small (256 KiB, a few per
// thread in flight) so the last block leaves little imbalance, and a thread whose block is done
// out of turn goes on to the next one instead of waiting for the writer; whichever thread
// completes the block that is next in order writes it, and every later block that is ready.
// The buffers are allocated once, before any thread starts, and reused, so their page faults
// are paid once for a few MiB, not for the whole output. With writeback::as_written the writer
// starts the disk's writeback of a regular file as it goes (write_behind.hpp), so that replacing
// an existing file does not pay it all inside the final rename(2).

#include <algorithm>
#include <cerrno>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include "dipole/io/csv_writer.hpp"
#include "dipole/io/worker_threads.hpp"
#include "dipole/io/write_behind.hpp"

namespace dipole::io {

/// Bytes a block may hold at most: big enough that write(2) calls are few, small enough that a
/// few per thread stay in cache and the last block is a small share of a short run.
inline constexpr std::size_t stream_block_bytes = std::size_t(1) << 18;

/// encode_range(k_begin, k_end, out) writes rows k_begin .. k_end - 1 at `out` (at most
/// `max_row_bytes` each) and returns the end of what it wrote; it is called from several threads
/// at once, for different rows, with ranges of a block at most (a few thousand rows).
/// progress(done) is called now and then, never from two threads at once. `when`: see
/// write_behind.hpp (output_target::writeback_policy() chooses it). Returns 0, or the errno of
/// the first failed write or start of writeback.
template <class EncodeRange, class Progress>
int stream_encoded_ranges(int fd, std::int64_t rows, std::size_t max_row_bytes, int threads,
                          const EncodeRange& encode_range, const Progress& progress,
                          writeback when = writeback::deferred) {
  const std::int64_t block_rows =
      std::max<std::int64_t>(64, std::int64_t(stream_block_bytes / max_row_bytes));
  const std::int64_t blocks = (rows + block_rows - 1) / block_rows;
  threads = int(std::clamp<std::int64_t>(threads, 1, std::max<std::int64_t>(1, blocks)));
  // One buffer is enough for one thread; several let a thread run ahead of the writer.
  const int buffers = threads == 1 ? 1 : 3 * threads;
  const std::size_t buffer_bytes = std::size_t(block_rows) * max_row_bytes;

  std::vector<std::unique_ptr<char[]>> buffer(static_cast<std::size_t>(buffers));
  for (auto& b : buffer) b.reset(new char[buffer_bytes]);
  std::vector<std::size_t> length(static_cast<std::size_t>(buffers), 0);
  std::vector<char> ready(static_cast<std::size_t>(buffers), 0);

  std::mutex m;
  std::condition_variable changed;
  std::int64_t next_claim = 0;  // the next block to encode
  std::int64_t next_write = 0;  // the next block to write
  bool writing = false;         // a thread is writing blocks out
  int first_error = 0;
  write_behind behind(fd, when);  // used by the writing thread only

  // Writes every ready block from next_write on, in order. Called, and returns, with the lock.
  auto write_ready = [&](std::unique_lock<std::mutex>& lock) {
    writing = true;
    while (!first_error && next_write < blocks && ready[std::size_t(next_write % buffers)]) {
      const std::size_t slot = std::size_t(next_write % buffers);
      lock.unlock();
      int err = write_all(fd, buffer[slot].get(), length[slot]);
      if (!err) err = behind.wrote(length[slot]);
      lock.lock();
      ready[slot] = 0;
      if (err) first_error = err;
      ++next_write;
      progress(std::min(rows, next_write * block_rows));
      changed.notify_all();
    }
    writing = false;
  };
  auto worker = [&] {
    std::unique_lock<std::mutex> lock(m);
    for (;;) {
      changed.wait(lock, [&] {
        return first_error || next_claim >= blocks || next_claim < next_write + buffers;
      });
      if (first_error || next_claim >= blocks) return;
      const std::int64_t b = next_claim++;
      const std::size_t slot = std::size_t(b % buffers);
      lock.unlock();
      char* const begin = buffer[slot].get();
      char* out = begin;
      const std::int64_t end = std::min(rows, (b + 1) * block_rows);
      out = encode_range(b * block_rows, end, out);
      lock.lock();
      length[slot] = std::size_t(out - begin);
      ready[slot] = 1;
      if (!writing) write_ready(lock);
    }
  };

  // Each on a CPU of its own from the start (worker_threads.hpp); if fewer can be started,
  // the same bytes come a little later.
  worker_threads<decltype(worker)> pool(threads - 1, worker);
  worker();  // this thread is a worker too
  pool.join();
  return first_error;
}

/// The rows a chunk holds and the values a row may have at most, for stream_filled_rows.
inline constexpr std::size_t rows_per_chunk = 64;
inline constexpr std::size_t max_row_values = 16;

/// Rows computed a chunk at a time and encoded one by one: fill(k0, n, values) writes the values
/// of rows k0 .. k0 + n - 1 (n <= rows_per_chunk), row k0 + j's from values + j * max_row_values;
/// put_row(row_values, out) encodes one row at `out` (at most `max_row_bytes`) and returns the
/// end of what it wrote. Both are called from several threads at once, for different rows; a
/// chunk never straddles two blocks, and each block's chunks start at the block's first row.
/// progress and `when` as for stream_encoded_ranges. Returns 0, or the errno of the first failed
/// write or start of writeback.
template <class Fill, class PutRow, class Progress>
int stream_filled_rows(int fd, std::int64_t rows, std::size_t max_row_bytes, int threads,
                       const Fill& fill, const PutRow& put_row, const Progress& progress,
                       writeback when = writeback::deferred) {
  auto encode_range = [&](std::int64_t k_begin, std::int64_t k_end, char* out) {
    double values[rows_per_chunk * max_row_values];
    for (std::int64_t k0 = k_begin; k0 < k_end; k0 += std::int64_t(rows_per_chunk)) {
      const auto n = std::size_t(std::min<std::int64_t>(std::int64_t(rows_per_chunk), k_end - k0));
      fill(k0, n, values);
      for (std::size_t j = 0; j < n; ++j) out = put_row(values + j * max_row_values, out);
    }
    return out;
  };
  return stream_encoded_ranges(fd, rows, max_row_bytes, threads, encode_range, progress, when);
}

/// stream_filled_rows with each row's first `columns` values written as a CSV row; EINVAL if
/// `columns` exceeds max_row_values.
template <class Fill, class Progress>
int stream_csv_rows(int fd, std::int64_t rows, std::size_t columns, int threads, const Fill& fill,
                    const Progress& progress, writeback when = writeback::deferred) {
  if (columns > max_row_values) return EINVAL;
  auto put_row = [columns](const double* values, char* out) {
    return csv_writer::format_row(out, values, columns);
  };
  return stream_filled_rows(fd, rows, csv_writer::max_row_chars(columns), threads, fill, put_row,
                            progress, when);
}

}  // namespace dipole::io
