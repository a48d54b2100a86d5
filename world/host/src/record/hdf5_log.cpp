// HDF5 through its C API: the library every HDF5 reader (h5py, pandas, MATLAB)
// builds on, whose calls each return a status that is checked here; the C++
// wrapper would add a second library and exceptions of its own for nothing.
#include "pushbench/host/record/hdf5_log.hpp"

#include <hdf5.h>
#include <pthread.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <thread>

#include "pushbench/host/record/log_reader.hpp"

namespace pb::host {

namespace {

static_assert(sizeof(hid_t) == sizeof(std::int64_t), "hid_t is stored as int64_t");

// Before the library's first use: no atexit clean-up. HDF5 1.10's clean-up
// crashes on a file whose close failed (a full disk); the files are closed by
// their owners, and what the process holds at exit the kernel releases.
void useHdf5() {
  static const bool once = [] {
    H5dont_atexit();
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors are reported by the caller, not printed by the library
    return true;
  }();
  (void)once;
}

// The innermost message of HDF5's error stack (it names errno for a failed system call).
herr_t innermost(unsigned n, const H5E_error2_t* e, void* out) {
  if (n == 0 && e->desc) *static_cast<std::string*>(out) = e->desc;
  return 0;
}

std::string hdf5Reason() {
  const int err = errno;
  std::string desc;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_DOWNWARD, innermost, &desc);
  H5Eclear2(H5E_DEFAULT);
  if (err != 0) return std::strerror(err);
  return desc.empty() ? "HDF5 error" : desc;
}

// Writes a string attribute (scalar) or a list of strings (1-D), variable length UTF-8.
bool stringAttribute(hid_t obj, const char* name, const std::vector<std::string>& values, bool scalar) {
  std::vector<const char*> ptrs;
  for (const auto& v : values) ptrs.push_back(v.c_str());
  const hid_t type = H5Tcopy(H5T_C_S1);
  if (type < 0) return false;
  H5Tset_size(type, H5T_VARIABLE);
  H5Tset_cset(type, H5T_CSET_UTF8);
  const hsize_t n = values.size();
  const hid_t space = scalar ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, nullptr);
  const hid_t attr = space < 0 ? -1 : H5Acreate2(obj, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  const bool ok = attr >= 0 && H5Awrite(attr, type, ptrs.data()) >= 0;
  if (attr >= 0) H5Aclose(attr);
  if (space >= 0) H5Sclose(space);
  H5Tclose(type);
  return ok;
}

// The logs open in this process (a run has two: data and timing), for saveRunLogAfterCrash().
Hdf5Log* g_open[4] = {nullptr, nullptr, nullptr, nullptr};

}  // namespace

void saveRunLogAfterCrash() noexcept {
  for (Hdf5Log*& log : g_open) {
    Hdf5Log* l = log;
    log = nullptr;
    if (l == nullptr) continue;
    try {
      l->close();
    } catch (...) {
    }
  }
}

Hdf5Log::Hdf5Log(const std::string& path, const std::vector<LogGroup>& groups, const std::vector<LogAttribute>& attributes,
                 const Hdf5LogOptions& options)
    : path_(path), chunk_rows_(static_cast<std::size_t>(options.chunk_rows)) {
  useHdf5();
  errno = 0;
  const hid_t fcpl = H5Pcreate(H5P_FILE_CREATE);
  H5Pset_obj_track_times(fcpl, 0);
  file_ = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, fcpl, H5P_DEFAULT);
  H5Pclose(fcpl);
  if (file_ < 0) fail("cannot create the log");
  // errno is cleared before each call whose failure is HDF5's own: a stale one would name the wrong cause.
  errno = 0;
  for (const auto& a : attributes)
    if (!stringAttribute(file_, a.name.c_str(), {a.value}, true)) fail("cannot write the log");
  std::vector<std::string> order;
  for (const auto& g : groups)
    if (!g.channels.empty()) order.push_back(g.name);
  if (!stringAttribute(file_, "groups", order, false)) fail("cannot write the log");
  std::size_t first = 0;
  for (const auto& g : groups) {
    Dataset d;
    d.first = first;
    d.width = g.channels.size();
    first += d.width;
    if (d.width == 0) continue;  // an empty group (no disturbances, no telemetry) has no dataset
    const bool single = std::find(options.float32_groups.begin(), options.float32_groups.end(), g.name) != options.float32_groups.end();
    const hsize_t dims[2] = {d.width, 0}, max[2] = {d.width, H5S_UNLIMITED}, chunk[2] = {d.width, chunk_rows_};
    const hid_t space = H5Screate_simple(2, dims, max);
    const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
    H5Pset_obj_track_times(dcpl, 0);
    H5Pset_chunk(dcpl, 2, chunk);
    if (options.compression > 0) {
      H5Pset_shuffle(dcpl);
      H5Pset_deflate(dcpl, static_cast<unsigned>(options.compression));
    }
    d.id = H5Dcreate2(file_, g.name.c_str(), single ? H5T_IEEE_F32LE : H5T_IEEE_F64LE, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
    H5Pclose(dcpl);
    H5Sclose(space);
    if (d.id < 0) fail("cannot create dataset " + g.name + " in the log");
    sets_.push_back(d);
    errno = 0;
    if (!stringAttribute(sets_.back().id, "channels", g.channels, false) ||
        !stringAttribute(sets_.back().id, "units", g.units, false) ||
        !stringAttribute(sets_.back().id, "description", {g.description}, true))
      fail("cannot write the log");
  }
  if (H5Fflush(file_, H5F_SCOPE_LOCAL) < 0) fail("cannot write the log");
  chunks_.resize(kChunkBuffers);
  for (auto& c : chunks_) c.values.assign(chunk_rows_ * first, 0.0);
  // A library built without thread safety may only be called from one thread.
  hbool_t safe = 0;
  threaded_ = H5is_library_threadsafe(&safe) >= 0 && safe;
  if (threaded_) writer_ = std::thread([this] { writerLoop(); });
  for (Hdf5Log*& slot : g_open)
    if (slot == nullptr) {
      slot = this;
      break;
    }
}

Hdf5Log::~Hdf5Log() { release(); }

void Hdf5Log::stopWriter() {
  if (!writer_.joinable()) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_writer_.notify_one();
  if (writer_.get_id() == std::this_thread::get_id()) {  // a crash on the writer itself: nothing to wait for
    writer_.detach();
    return;
  }
  writer_.join();
}

void Hdf5Log::release() {
  for (Hdf5Log*& slot : g_open)
    if (slot == this) slot = nullptr;
  stopWriter();
  for (auto& d : sets_)
    if (d.id >= 0) H5Dclose(d.id), d.id = -1;
  if (file_ >= 0) H5Fclose(file_), file_ = -1;
  H5Eclear2(H5E_DEFAULT);
}

void Hdf5Log::fail(const std::string& what) {
  const std::string reason = hdf5Reason();
  release();
  throw LogWriteError(path_ + ": " + what + ": " + reason);
}

void Hdf5Log::throwWriterError() {
  std::string e;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    e = error_;
  }
  release();
  throw LogWriteError(e);
}

void Hdf5Log::writeRow(const double* values) {
  if (file_ < 0) throw LogWriteError(path_ + ": internal error: row written after close");
  double* to = chunks_[handed_ % kChunkBuffers].values.data() + buffered_;
  for (const auto& d : sets_)
    for (std::size_t c = d.first; c < d.first + d.width; ++c) to[c * chunk_rows_] = values[c];
  if (++buffered_ == chunk_rows_) handOver();
}

void Hdf5Log::handOver() {
  if (buffered_ == 0) return;
  chunks_[handed_ % kChunkBuffers].rows = buffered_;
  buffered_ = 0;
  if (!threaded_) {
    ++handed_;
    if (!storeChunk(chunks_[(handed_ - 1) % kChunkBuffers])) throwWriterError();
    ++stored_;
    return;
  }
  std::unique_lock<std::mutex> lock(mutex_);
  ++handed_;
  wake_writer_.notify_one();
  // The next buffer must have been stored before it is filled again.
  wake_run_.wait(lock, [this] { return handed_ - stored_ < kChunkBuffers || !error_.empty() || out_of_memory_; });
  if (!error_.empty() || out_of_memory_) {
    lock.unlock();
    throwWriterError();
  }
}

void Hdf5Log::writerLoop() {
  pthread_setname_np(pthread_self(), "pb-log-writer");  // its own line in top and perf
  // The error stack's printing is set per thread: this one's too (a full disk
  // would otherwise print some 200 lines of HDF5-DIAG before the one-line error).
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    wake_writer_.wait(lock, [this] { return stored_ < handed_ || stop_; });
    if (stored_ == handed_) return;  // stopped, everything stored
    const Chunk& c = chunks_[stored_ % kChunkBuffers];
    lock.unlock();
    bool ok = false;
    try {
      ok = storeChunk(c);
    } catch (const std::bad_alloc&) {  // the message itself could not be built
      out_of_memory_ = true;
    }
    lock.lock();
    if (out_of_memory_ && error_.empty()) {
      try {
        error_ = path_ + ": cannot write the log: out of memory";
      } catch (const std::bad_alloc&) {
      }
    }
    if (!ok) {
      wake_run_.notify_all();
      return;
    }
    ++stored_;
    wake_run_.notify_all();
  }
}

bool Hdf5Log::storeChunk(const Chunk& c) {
  errno = 0;
  for (auto& d : sets_) {
    const hsize_t extent[2] = {d.width, written_ + c.rows};
    bool ok = H5Dset_extent(d.id, extent) >= 0;
    if (ok) {
      const hid_t file_space = H5Dget_space(d.id);
      const hsize_t start[2] = {0, written_}, count[2] = {d.width, c.rows};
      H5Sselect_hyperslab(file_space, H5S_SELECT_SET, start, nullptr, count, nullptr);
      const hsize_t whole[2] = {d.width, chunk_rows_}, origin[2] = {0, 0};
      const hid_t mem_space = H5Screate_simple(2, whole, nullptr);
      H5Sselect_hyperslab(mem_space, H5S_SELECT_SET, origin, nullptr, count, nullptr);
      ok = H5Dwrite(d.id, H5T_NATIVE_DOUBLE, mem_space, file_space, H5P_DEFAULT, c.values.data() + d.first * chunk_rows_) >= 0;
      H5Sclose(mem_space);
      H5Sclose(file_space);
    }
    if (!ok) {
      const std::string reason = hdf5Reason();
      std::lock_guard<std::mutex> lock(mutex_);
      error_ = path_ + ": cannot write the log: " + reason;
      return false;
    }
  }
  written_ += c.rows;
  // On disk and consistent after every chunk: a run killed later keeps what came before.
  if (H5Fflush(file_, H5F_SCOPE_LOCAL) < 0) {
    const std::string reason = hdf5Reason();
    std::lock_guard<std::mutex> lock(mutex_);
    error_ = path_ + ": cannot write the log: " + reason;
    return false;
  }
  return true;
}

void Hdf5Log::close() {
  if (file_ < 0) return;
  handOver();
  stopWriter();  // the writer stores every chunk handed over, then ends
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!error_.empty()) {
      const std::string e = error_;
      error_.clear();
      release();
      throw LogWriteError(e);
    }
  }
  errno = 0;
  for (auto& d : sets_)
    if (H5Dclose(d.id) < 0) d.id = -1, fail("cannot write the log");
    else d.id = -1;
  const herr_t rc = H5Fclose(file_);
  file_ = -1;
  if (rc < 0) fail("cannot write the log");
}

}  // namespace pb::host

// ---- reading --------------------------------------------------------------------------------------

namespace pb::host {

namespace {

// A 1-D attribute of variable-length strings.
bool readStrings(hid_t obj, const char* name, std::vector<std::string>& out) {
  if (H5Aexists(obj, name) <= 0) return false;
  const hid_t attr = H5Aopen(obj, name, H5P_DEFAULT);
  const hid_t space = H5Aget_space(attr);
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, H5T_VARIABLE);
  H5Tset_cset(type, H5T_CSET_UTF8);
  std::vector<char*> raw(static_cast<std::size_t>(n > 0 ? n : 0), nullptr);
  const bool ok = n >= 0 && H5Aread(attr, type, raw.data()) >= 0;
  if (ok) {
    for (char* s : raw) out.emplace_back(s ? s : "");
    H5Dvlen_reclaim(type, space, H5P_DEFAULT, raw.data());
  }
  H5Tclose(type);
  H5Sclose(space);
  H5Aclose(attr);
  return ok;
}

}  // namespace

std::unique_ptr<LogReader> readHdf5Log(const std::filesystem::path& file) {
  useHdf5();
  const std::string f = file.string();
  errno = 0;
  const hid_t h = H5Fopen(f.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (h < 0) {
    // A file that is there but is no HDF5 file (truncated, junk): HDF5's own
    // words, not an errno its probing left behind.
    const int err = errno;
    std::error_code ec;
    const bool there = std::filesystem::is_regular_file(file, ec);
    const std::string reason = hdf5Reason();
    throw HostError(f + ": cannot read the log: " +
                    (there && err != EACCES ? std::string("not a readable HDF5 file (truncated, or not a log)") : reason));
  }
  auto log = std::make_unique<TableLog>();
  // The groups in the writer's order (the root attribute "groups").
  std::vector<std::string> order;
  if (!readStrings(h, "groups", order)) {
    H5Fclose(h);
    throw HostError(f + ": not a pushbench run log (no 'groups' attribute)");
  }
  bool first = true;
  for (const auto& g : order) {
    if (H5Lexists(h, g.c_str(), H5P_DEFAULT) <= 0) continue;
    const hid_t d = H5Dopen2(h, g.c_str(), H5P_DEFAULT);
    std::vector<std::string> names;
    const hid_t space = d < 0 ? -1 : H5Dget_space(d);
    hsize_t dims[2] = {0, 0};
    const bool shape_ok = space >= 0 && H5Sget_simple_extent_ndims(space) == 2 && H5Sget_simple_extent_dims(space, dims, nullptr) == 2;
    if (d < 0 || !shape_ok || !readStrings(d, "channels", names) || names.size() != dims[0]) {
      if (space >= 0) H5Sclose(space);
      if (d >= 0) H5Dclose(d);
      H5Fclose(h);
      throw HostError(f + ": dataset " + g + ": not a run log channel group ([channels, rows] with a 'channels' attribute)");
    }
    std::vector<double> buf(static_cast<std::size_t>(dims[0] * dims[1]));
    const herr_t rc = buf.empty() ? 0 : H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data());
    H5Sclose(space);
    H5Dclose(d);
    if (rc < 0) {
      H5Fclose(h);
      throw HostError(f + ": dataset " + g + ": cannot read: " + hdf5Reason());
    }
    const std::size_t width = static_cast<std::size_t>(dims[0]), rows = static_cast<std::size_t>(dims[1]);
    log->n_rows = first ? rows : std::min(log->n_rows, rows);
    first = false;
    for (std::size_t c = 0; c < width; ++c) {
      log->names.push_back(names[c]);
      log->cols.emplace_back(buf.begin() + static_cast<long>(c * rows), buf.begin() + static_cast<long>((c + 1) * rows));
    }
  }
  H5Fclose(h);
  for (auto& c : log->cols) c.resize(log->n_rows);
  if (log->names.empty() || log->names[0] != "time") throw HostError(f + ": the first channel must be 'time'");
  return log;
}

}  // namespace pb::host
