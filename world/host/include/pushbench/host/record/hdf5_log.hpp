// The HDF5 run log (docs/cli.md "Run log"): one 2-D dataset [channels, rows]
// per channel group, one chunk per chunk_rows rows (each channel's values
// contiguous: byte shuffling then groups like bytes of one signal) and deflate, attributes "channels", "units", "description";
// the file's root attributes carry what the run was (scenario, controller).
//
// Off the hot path: rows are copied into a chunk buffer; a full buffer is
// handed to the log's writer thread, which converts, compresses, writes and
// flushes it while the run fills the next one. The buffers (kChunkBuffers of
// them) are allocated at creation; the tick only copies doubles and, once per
// chunk, signals the writer (it waits only when every buffer is still queued).
// The writer performs the same HDF5 calls in the same order as a synchronous
// writer would, and no object timestamps are stored: identical runs give
// identical files, byte for byte.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "pushbench/host/record/run_log.hpp"

namespace pb::host {

// How the values of a group are stored in the file (scenario `log.precision`).
enum class LogPrecision { Float64, Float32 };

struct Hdf5LogOptions {
  long chunk_rows = 1000;
  int compression = 1;                   // deflate level after byte shuffling, 0 = none
  std::vector<std::string> float32_groups;  // stored as IEEE single (rounded to nearest); the rest as double
};

class Hdf5Log final : public LogWriter {
 public:
  // Filled chunk buffers that may wait for the writer before the run waits for it.
  static constexpr std::size_t kChunkBuffers = 3;

  // Creates (truncates) the file with its datasets and attributes. Throws
  // LogWriteError "FILE: cannot write the log: REASON".
  Hdf5Log(const std::string& path, const std::vector<LogGroup>& groups, const std::vector<LogAttribute>& attributes,
          const Hdf5LogOptions& options);
  ~Hdf5Log() override;
  Hdf5Log(const Hdf5Log&) = delete;
  Hdf5Log& operator=(const Hdf5Log&) = delete;

  // A write error of an earlier chunk (reported by the writer thread) is thrown here.
  void writeRow(const double* values) override;
  // Hands over the rows still buffered, waits for the writer to store every
  // chunk and closes the file. Also called from a crash or time-limit path on
  // another thread while the run's thread is elsewhere (not inside writeRow).
  void close() override;

 private:
  struct Dataset {
    std::int64_t id = -1;
    std::size_t first = 0, width = 0;  // the group's span of a row
  };
  // One chunk of rows of every group: group g's channel c, row r at
  // (first_g + c) * chunk_rows + r, i.e. each group's block is its dataset's chunk.
  struct Chunk {
    std::vector<double> values;
    std::size_t rows = 0;
  };
  void handOver();                  // the chunk being filled goes to the writer
  void writerLoop();                // the writer thread
  bool storeChunk(const Chunk& c);  // HDF5 calls of one chunk; false (with error_) on failure
  void stopWriter();
  [[noreturn]] void fail(const std::string& what);
  void throwWriterError();
  void release();

  std::string path_;
  std::int64_t file_ = -1;
  std::vector<Dataset> sets_;
  std::size_t chunk_rows_ = 0, buffered_ = 0;
  unsigned long long written_ = 0;  // rows stored in the file (writer thread)
  std::vector<Chunk> chunks_;       // kChunkBuffers; chunk n lives in chunks_[n % kChunkBuffers]

  // Shared with the writer thread, under mutex_.
  std::mutex mutex_;
  std::condition_variable wake_writer_, wake_run_;
  unsigned long long handed_ = 0, stored_ = 0;  // chunks handed over / stored
  bool stop_ = false;
  std::string error_;  // the writer's failure, "" while none
  bool out_of_memory_ = false;  // the writer ran out of memory (error_ may then be empty)
  std::thread writer_;
  bool threaded_ = false;  // false if the HDF5 library is not thread-safe: chunks are stored at hand-over
};

}  // namespace pb::host
