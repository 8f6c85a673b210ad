#pragma once
// Streams rows k = 0 .. N-1 of doubles as CSV to a file descriptor, on one thread or several.
// With several, blocks of rows are formatted in parallel and written strictly in order, so the
// bytes are identical to the one-thread path whatever the thread count.

#include <atomic>
#include <cerrno>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

#include "csv_writer.hpp"

namespace dipole::app {

/// write_row(k, out) appends row k, at most max_row_bytes bytes, to the csv_writer `out` (room
/// for it is reserved before the call): rows of any kind, text included. progress(done) is
/// called now and then, never from two threads at once. Returns 0, or the errno of the first
/// failed write.
template <class WriteRow, class Progress>
int stream_rows_with(int fd, std::int64_t rows, std::size_t max_row_bytes, int threads,
                     const WriteRow& write_row, const Progress& progress) {
  constexpr std::int64_t block_rows = 16384;
  const std::size_t row_bytes = max_row_bytes;

  if (threads <= 1 || rows <= block_rows) {
    csv_writer out(fd);
    for (std::int64_t k = 0; k < rows; ++k) {
      if (!out.reserve(row_bytes)) return out.error();
      write_row(k, out);
      if ((k & 0xFFFF) == 0) progress(k);
    }
    return out.flush() ? 0 : out.error();
  }

  const std::int64_t blocks = (rows + block_rows - 1) / block_rows;
  std::mutex m;
  std::condition_variable turn_changed;
  std::int64_t next_block = 0;  // the block whose turn it is to be written
  std::atomic<int> first_error{0};

  // Every buffer is allocated before any thread starts (big enough for a whole block, so it
  // never flushes on its own): an allocation failure cannot strand a started worker.
  std::vector<std::unique_ptr<csv_writer>> buffers;
  buffers.reserve(std::size_t(threads));
  for (int id = 0; id < threads; ++id)
    buffers.push_back(std::make_unique<csv_writer>(fd, std::size_t(block_rows) * row_bytes + 1));

  auto fail = [&](int err) {  // call with the mutex held
    int expected = 0;
    first_error.compare_exchange_strong(expected, err);
    turn_changed.notify_all();
  };
  auto worker = [&](int id) {
    csv_writer& buf = *buffers[std::size_t(id)];
    for (std::int64_t b = id; b < blocks; b += threads) {
      if (first_error.load()) return;
      const std::int64_t end = std::min(rows, (b + 1) * block_rows);
      for (std::int64_t k = b * block_rows; k < end; ++k) {
        write_row(k, buf);
      }
      std::unique_lock<std::mutex> lock(m);
      turn_changed.wait(lock, [&] { return next_block == b || first_error.load(); });
      if (first_error.load()) return;
      lock.unlock();
      const bool ok = buf.flush();  // only the block whose turn it is writes
      lock.lock();
      if (!ok) fail(buf.error());
      ++next_block;
      turn_changed.notify_all();
      progress(end);  // under the lock: the meter is not thread-safe, and it is cheap
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(std::size_t(threads));
  for (int id = 0; id < threads; ++id) {
    try {
      pool.emplace_back(worker, id);
    } catch (const std::system_error& e) {  // no thread: the started ones must not wait for it
      const std::lock_guard<std::mutex> lock(m);
      fail(e.code().value() ? e.code().value() : EAGAIN);
      break;
    }
  }
  for (auto& t : pool) t.join();
  return first_error.load();
}

/// fill(k, values) writes the `columns` values of row k, written as one CSV row of doubles
/// (the rules of stream_rows_with).
template <class Fill, class Progress>
int stream_rows(int fd, std::int64_t rows, std::size_t columns, int threads, const Fill& fill,
                const Progress& progress) {
  auto write_row = [&](std::int64_t k, csv_writer& out) {
    thread_local std::vector<double> values;  // one scratch row per thread, kept across rows
    values.resize(columns);
    fill(k, values.data());
    out.row(values.data(), columns);
  };
  return stream_rows_with(fd, rows, columns * (csv_writer::max_number_chars + 1) + 1, threads,
                          write_row, progress);
}

}  // namespace dipole::app
