// HDF5 through its C API: the library every HDF5 reader (h5py, pandas, MATLAB)
// builds on, whose calls each return a status that is checked here; the C++
// wrapper would add a second library and exceptions of its own for nothing.
#include "pushbench/host/hdf5_log.hpp"

#include <hdf5.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "pushbench/host/log_reader.hpp"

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
                 long chunk_rows, int compression)
    : path_(path), chunk_rows_(static_cast<std::size_t>(chunk_rows)) {
  useHdf5();
  errno = 0;
  const hid_t fcpl = H5Pcreate(H5P_FILE_CREATE);
  H5Pset_obj_track_times(fcpl, 0);
  file_ = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, fcpl, H5P_DEFAULT);
  H5Pclose(fcpl);
  if (file_ < 0) fail("cannot create the log");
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
    d.buffer.assign(chunk_rows_ * d.width, 0.0);
    const hsize_t dims[2] = {0, d.width}, max[2] = {H5S_UNLIMITED, d.width}, chunk[2] = {chunk_rows_, 1};
    const hid_t space = H5Screate_simple(2, dims, max);
    const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
    H5Pset_obj_track_times(dcpl, 0);
    H5Pset_chunk(dcpl, 2, chunk);
    if (compression > 0) {
      H5Pset_shuffle(dcpl);
      H5Pset_deflate(dcpl, static_cast<unsigned>(compression));
    }
    d.id = H5Dcreate2(file_, g.name.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
    H5Pclose(dcpl);
    H5Sclose(space);
    if (d.id < 0) fail("cannot create dataset " + g.name + " in the log");
    sets_.push_back(std::move(d));
    if (!stringAttribute(sets_.back().id, "channels", g.channels, false) ||
        !stringAttribute(sets_.back().id, "units", g.units, false) ||
        !stringAttribute(sets_.back().id, "description", {g.description}, true))
      fail("cannot write the log");
  }
  if (H5Fflush(file_, H5F_SCOPE_LOCAL) < 0) fail("cannot write the log");
  for (Hdf5Log*& slot : g_open)
    if (slot == nullptr) {
      slot = this;
      break;
    }
}

Hdf5Log::~Hdf5Log() { release(); }

void Hdf5Log::release() {
  for (Hdf5Log*& slot : g_open)
    if (slot == this) slot = nullptr;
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

void Hdf5Log::writeRow(const double* values) {
  if (file_ < 0) throw LogWriteError(path_ + ": internal error: row written after close");
  for (auto& d : sets_) std::memcpy(d.buffer.data() + buffered_ * d.width, values + d.first, d.width * sizeof(double));
  if (++buffered_ == chunk_rows_) writeChunk();
}

void Hdf5Log::writeChunk() {
  if (buffered_ == 0) return;
  errno = 0;
  for (auto& d : sets_) {
    const hsize_t extent[2] = {written_ + buffered_, d.width};
    if (H5Dset_extent(d.id, extent) < 0) fail("cannot write the log");
    const hid_t file_space = H5Dget_space(d.id);
    const hsize_t start[2] = {written_, 0}, count[2] = {buffered_, d.width};
    H5Sselect_hyperslab(file_space, H5S_SELECT_SET, start, nullptr, count, nullptr);
    const hid_t mem_space = H5Screate_simple(2, count, nullptr);
    const herr_t rc = H5Dwrite(d.id, H5T_NATIVE_DOUBLE, mem_space, file_space, H5P_DEFAULT, d.buffer.data());
    H5Sclose(mem_space);
    H5Sclose(file_space);
    if (rc < 0) fail("cannot write the log");
  }
  written_ += buffered_;
  buffered_ = 0;
  // On disk and consistent after every chunk: a run killed later keeps what came before.
  if (H5Fflush(file_, H5F_SCOPE_LOCAL) < 0) fail("cannot write the log");
}

void Hdf5Log::close() {
  if (file_ < 0) return;
  writeChunk();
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

// Column-major storage of a fully read HDF5 log.
class Hdf5Table final : public LogReader {
 public:
  std::vector<std::string> names;
  std::vector<std::vector<double>> cols;
  std::size_t n_rows = 0;
  const std::vector<std::string>& channels() const override { return names; }
  std::size_t rows() const override { return n_rows; }
  const std::vector<double>& column(std::size_t c) const override { return cols.at(c); }
};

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
  const hid_t h = H5Fopen(f.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (h < 0) throw HostError(f + ": cannot read the log: " + hdf5Reason());
  auto log = std::make_unique<Hdf5Table>();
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
    if (d < 0 || !shape_ok || !readStrings(d, "channels", names) || names.size() != dims[1]) {
      if (space >= 0) H5Sclose(space);
      if (d >= 0) H5Dclose(d);
      H5Fclose(h);
      throw HostError(f + ": dataset " + g + ": not a run log channel group ([rows, channels] with a 'channels' attribute)");
    }
    std::vector<double> buf(static_cast<std::size_t>(dims[0] * dims[1]));
    const herr_t rc = buf.empty() ? 0 : H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data());
    H5Sclose(space);
    H5Dclose(d);
    if (rc < 0) {
      H5Fclose(h);
      throw HostError(f + ": dataset " + g + ": cannot read: " + hdf5Reason());
    }
    const std::size_t rows = static_cast<std::size_t>(dims[0]), width = static_cast<std::size_t>(dims[1]);
    log->n_rows = first ? rows : std::min(log->n_rows, rows);
    first = false;
    for (std::size_t c = 0; c < width; ++c) {
      std::vector<double> col(rows);
      for (std::size_t r = 0; r < rows; ++r) col[r] = buf[r * width + c];
      log->names.push_back(names[c]);
      log->cols.push_back(std::move(col));
    }
  }
  H5Fclose(h);
  for (auto& c : log->cols) c.resize(log->n_rows);
  if (log->names.empty() || log->names[0] != "time") throw HostError(f + ": the first channel must be 'time'");
  return log;
}

}  // namespace pb::host
