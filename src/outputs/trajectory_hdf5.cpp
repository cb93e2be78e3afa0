#include "swarmbox/outputs/trajectory_hdf5.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <bit>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <system_error>

#include "hdf5_handle.hpp"
#include "spool_file.hpp"
#include "swarmbox/sim/parallel.hpp"
#include "swarmbox/vec2.hpp"
#include "swarmbox/version.hpp"

namespace swarmbox {
namespace fs = std::filesystem;
using hdf5::checked;
using hdf5::Handle;

namespace {

// deflate level 1 after the byte shuffle: level 6 saves 2% more of a swarm's file (BENCHMARKS.md,
// Trajectory formats), at several times the time
constexpr int kDeflateLevel = 1;
constexpr std::size_t kChunkDoubles = 1 << 16;  // 512 kB per chunk, uncompressed
constexpr std::size_t kMaxRobotsPerChunk = 8192;

// one per-robot array of the file: its name and how many numbers each robot has per step
struct Field {
  const char* name;
  int components;
};
constexpr Field kPosition{"position", 2}, kVelocity{"velocity", 2}, kHeading{"heading", 1}, kSpeed{"speed", 1},
    kControl{"control", 2};


Handle property_list(hid_t kind) { return {checked(H5Pcreate(kind), "cannot create an HDF5 property list"), H5Pclose}; }

// a dataset creation list: chunked, shuffled and deflated, no times stored (they would change the
// bytes of every run)
Handle chunked(const std::vector<hsize_t>& chunk) {
  Handle dcpl = property_list(H5P_DATASET_CREATE);
  H5Pset_chunk(dcpl.get(), static_cast<int>(chunk.size()), chunk.data());
  H5Pset_obj_track_times(dcpl.get(), false);
  H5Pset_shuffle(dcpl.get());
  H5Pset_deflate(dcpl.get(), kDeflateLevel);
  return dcpl;
}

Handle utf8_string(std::size_t size) {
  Handle type{H5Tcopy(H5T_C_S1), H5Tclose};
  H5Tset_size(type.get(), size == 0 ? H5T_VARIABLE : size);
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  H5Tset_strpad(type.get(), H5T_STR_NULLTERM);
  return type;
}

void string_attribute(hid_t on, const char* name, const std::string& value) {
  Handle type = utf8_string(0);
  Handle space{H5Screate(H5S_SCALAR), H5Sclose};
  Handle attribute{checked(H5Acreate2(on, name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
                           std::string("cannot write the attribute ") + name),
                   H5Aclose};
  const char* text = value.c_str();
  H5Awrite(attribute.get(), type.get(), &text);
}

template <class T>
void number_attribute(hid_t on, const char* name, hid_t type, T value) {
  Handle space{H5Screate(H5S_SCALAR), H5Sclose};
  Handle attribute{checked(H5Acreate2(on, name, type, space.get(), H5P_DEFAULT, H5P_DEFAULT),
                           std::string("cannot write the attribute ") + name),
                   H5Aclose};
  H5Awrite(attribute.get(), type, &value);
}

// Deflates a shuffled chunk, plane of bytes by plane: a plane a sample says will not compress (the
// low bytes of a mantissa are noise) is stored as it is, at memory speed; the others at
// kDeflateLevel. One zlib stream, as HDF5's deflate filter reads it.
void deflate_planes(const std::vector<unsigned char>& shuffled, std::size_t plane, std::vector<unsigned char>& out) {
  constexpr std::size_t kSample = 4096;
  z_stream z{};
  if (deflateInit(&z, kDeflateLevel) != Z_OK) throw std::runtime_error("trajectory.h5: cannot start zlib");
  out.resize(compressBound(static_cast<uLong>(shuffled.size())) + 64 * sizeof(double));
  z.next_out = out.data();
  z.avail_out = static_cast<uInt>(out.size());
  std::vector<unsigned char> sample(compressBound(kSample));
  int level = kDeflateLevel;
  bool ok = true;
  for (std::size_t b = 0; b < sizeof(double) && ok; ++b) {
    const unsigned char* bytes = shuffled.data() + b * plane;
    uLongf sampled = static_cast<uLongf>(sample.size());
    const std::size_t probe = std::min(kSample, plane);
    compress2(sample.data(), &sampled, bytes, static_cast<uLong>(probe), kDeflateLevel);
    const int wanted = sampled * 50 >= probe * 49 ? 0 : kDeflateLevel;  // saves under 2%: store it
    if (wanted != level) ok = deflateParams(&z, wanted, Z_DEFAULT_STRATEGY) == Z_OK;
    level = wanted;
    z.next_in = const_cast<unsigned char*>(bytes);
    z.avail_in = static_cast<uInt>(plane);
    while (ok && z.avail_in > 0) ok = deflate(&z, Z_NO_FLUSH) == Z_OK;
  }
  ok = ok && deflate(&z, Z_FINISH) == Z_STREAM_END;
  const std::size_t size = z.total_out;
  deflateEnd(&z);
  if (!ok) throw std::runtime_error("trajectory.h5: cannot compress a chunk");
  out.resize(size);
}

}  // namespace

std::pair<std::size_t, std::size_t> TrajectoryHdf5Writer::chunk_shape(std::size_t robots) {
  // blocks of equal size: they compress in about equal times
  const std::size_t blocks = std::max<std::size_t>(1, (robots + kMaxRobotsPerChunk - 1) / kMaxRobotsPerChunk);
  const std::size_t per_chunk = std::max<std::size_t>(1, (robots + blocks - 1) / blocks);
  const std::size_t steps = std::clamp<std::size_t>(kChunkDoubles / (2 * per_chunk), 1, 1024);
  return {per_chunk, steps};
}

// what a failed write names: the file grows in the temporary folder until the run is written out
const std::string kSpoolName = "trajectory.h5 (its temporary file in $TMPDIR or /tmp)";

// a system_error when the system said why (a full disk: the machine's failure, which a study stops for)
[[noreturn]] void throw_write_error(const std::string& what) {
  if (errno) throw std::system_error(errno, std::generic_category(), what);
  throw std::runtime_error(what);
}

struct TrajectoryHdf5Writer::File {
  std::unique_ptr<SpoolFile> spool;
  Handle file;
  Handle step_set, time_set;
  std::vector<Field> fields;  // the per-robot datasets, in the order of observe()'s rows
  std::vector<Handle> sets;
  bool speed_stored = true;
  std::size_t robots, per_chunk, steps_per_chunk, blocks;
  std::int64_t every, last_step;
  hsize_t rows_written = 0;
  // the rows not yet written: [row · robots + robot] · components + component, per field
  std::vector<std::vector<double>> rows;
  std::vector<std::int64_t> steps;
  std::vector<double> times;
  // one compressed chunk per (field, block): made on the workers, written in order
  struct Chunk {
    std::vector<unsigned char> shuffled, compressed;
  };
  std::vector<Chunk> chunks;
  std::vector<std::vector<std::size_t>> shares;  // the chunks each worker makes
  int library_fd = -1;                            // the descriptor the library writes through

  File() = default;
  File(const File&) = delete;
  File& operator=(const File&) = delete;
  ~File();
  void create(const World& world);
  void flush();
  void discard();
};

// A file given up (a failed write, a cancelled run): the library's descriptor is pointed at an
// anonymous memory file first, so that its closing writes succeed and its state is left clean. A
// close that fails half-way (the disk full) leaves an identifier the library trips over when it
// shuts down at exit (SIGSEGV, in a Python kernel too).
void TrajectoryHdf5Writer::File::discard() {
  if (!file.valid()) return;
  if (library_fd >= 0) {
    const int sink = ::memfd_create("swarmbox-discarded-h5", MFD_CLOEXEC);
    if (sink >= 0) {
      ::dup2(sink, library_fd);
      ::close(sink);
    }
  }
  for (Handle& set : sets) set.reset();
  time_set.reset();
  step_set.reset();
  file.reset();
}

TrajectoryHdf5Writer::File::~File() { discard(); }

void TrajectoryHdf5Writer::File::create(const World& world) {
  hdf5::quiet_errors();
  // a named temporary file, unlinked at once: the library writes through its descriptor, and a
  // duplicate of it keeps the file when the library closes it
  std::string name = (fs::temp_directory_path() / "swarmbox-h5-XXXXXX").string();
  const int made = ::mkstemp(name.data());
  if (made < 0) throw std::runtime_error("cannot create a temporary file in " + fs::temp_directory_path().string());
  ::close(made);
  Handle fcpl = property_list(H5P_FILE_CREATE);
  H5Pset_obj_track_times(fcpl.get(), false);
  file = Handle{H5Fcreate(name.c_str(), H5F_ACC_TRUNC, fcpl.get(), H5P_DEFAULT), H5Fclose};
  if (!file.valid()) {
    ::unlink(name.c_str());
    throw std::runtime_error("cannot create the HDF5 file " + name);
  }
  void* handle = nullptr;
  if (H5Fget_vfd_handle(file.get(), H5P_DEFAULT, &handle) < 0 || handle == nullptr) {
    ::unlink(name.c_str());
    throw std::runtime_error("cannot reach the descriptor of " + name);
  }
  library_fd = *static_cast<int*>(handle);
  const int kept = ::fcntl(library_fd, F_DUPFD_CLOEXEC, 0);
  ::unlink(name.c_str());
  if (kept < 0) throw std::runtime_error("cannot duplicate the descriptor of " + name);
  spool = std::make_unique<SpoolFile>(kept);

  const hid_t root = file.get();
  string_attribute(root, "schema", kTrajectoryHdf5Schema);
  string_attribute(root, "swarmbox_version", SWARMBOX_VERSION_STRING);
  string_attribute(root, "name", world.name);
  number_attribute(root, "dt", H5T_NATIVE_DOUBLE, world.time.dt);
  number_attribute(root, "steps", H5T_NATIVE_INT64, static_cast<std::int64_t>(world.time.steps));
  number_attribute(root, "every", H5T_NATIVE_INT64, every);
  number_attribute(root, "robots", H5T_NATIVE_INT64, static_cast<std::int64_t>(robots));

  // one per step: step and t
  const hsize_t zero = 0, unlimited = H5S_UNLIMITED, time_chunk = 4096;
  Handle series_space{H5Screate_simple(1, &zero, &unlimited), H5Sclose};
  Handle series_dcpl = chunked({time_chunk});
  step_set = Handle{checked(H5Dcreate2(root, "step", H5T_STD_I64LE, series_space.get(), H5P_DEFAULT, series_dcpl.get(),
                                       H5P_DEFAULT),
                            "cannot create the dataset step"),
                    H5Dclose};
  time_set = Handle{checked(H5Dcreate2(root, "t", H5T_IEEE_F64LE, series_space.get(), H5P_DEFAULT, series_dcpl.get(),
                                       H5P_DEFAULT),
                            "cannot create the dataset t"),
                    H5Dclose};
  // one per robot per step
  for (std::size_t f = 0; f < fields.size(); ++f) {
    const auto c = static_cast<hsize_t>(fields[f].components);
    const int rank = c == 1 ? 2 : 3;
    const hsize_t dims[3] = {0, robots, c}, max[3] = {H5S_UNLIMITED, robots, c};
    Handle space{H5Screate_simple(rank, dims, max), H5Sclose};
    std::vector<hsize_t> chunk{steps_per_chunk, per_chunk, c};
    chunk.resize(static_cast<std::size_t>(rank));
    Handle dcpl = chunked(chunk);
    sets[f] = Handle{checked(H5Dcreate2(root, fields[f].name, H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, dcpl.get(),
                                        H5P_DEFAULT),
                             std::string("cannot create the dataset ") + fields[f].name),
                     H5Dclose};
    rows[f].reserve(steps_per_chunk * robots * c);
  }
  // each robot's model, as text
  std::size_t longest = 1;
  for (const Robot& r : world.robots) longest = std::max(longest, std::strlen(to_string(r.model)) + 1);
  std::vector<char> models(robots * longest, '\0');
  for (std::size_t i = 0; i < robots; ++i) std::strcpy(&models[i * longest], to_string(world.robots[i].model));
  Handle model_type = utf8_string(longest);
  const hsize_t n = robots, model_chunk = std::max<hsize_t>(1, std::min<hsize_t>(robots, 1 << 16));
  Handle model_space{H5Screate_simple(1, &n, nullptr), H5Sclose};
  Handle model_dcpl = chunked({model_chunk});
  Handle model_set{checked(H5Dcreate2(root, "model", model_type.get(), model_space.get(), H5P_DEFAULT,
                                      model_dcpl.get(), H5P_DEFAULT),
                           "cannot create the dataset model"),
                   H5Dclose};
  if (robots > 0)
    checked(H5Dwrite(model_set.get(), model_type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, models.data()),
            "cannot write the dataset model", "trajectory.h5");
  chunks.resize(fields.size() * blocks);
  // the largest chunks first, each to the worker with the fewest bytes so far
  shares.resize(robots < 256 ? 1 : std::min(worker_threads(), chunks.size()));
  std::vector<std::size_t> order(chunks.size()), load(shares.size(), 0);
  for (std::size_t t = 0; t < order.size(); ++t) order[t] = t;
  const auto bytes = [&](std::size_t task) {
    const std::size_t block = task % blocks;
    return std::min(per_chunk, robots - block * per_chunk) * static_cast<std::size_t>(fields[task / blocks].components);
  };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return bytes(a) > bytes(b); });
  for (std::size_t task : order) {
    const auto least = static_cast<std::size_t>(std::min_element(load.begin(), load.end()) - load.begin());
    shares[least].push_back(task);
    load[least] += bytes(task);
  }
}

void TrajectoryHdf5Writer::File::flush() {
  const std::size_t buffered = steps.size();
  if (buffered == 0) return;
  const hsize_t total = rows_written + buffered;
  // the chunks, shuffled straight from the rows (zeros past the last robot or step) and deflated:
  // on the workers, each a share of about equal bytes
  run_chunks(shares.size(), [&](std::size_t share) {
    for (std::size_t task : shares[share]) {
      const std::size_t f = task / blocks, block = task % blocks;
      const std::size_t c = static_cast<std::size_t>(fields[f].components);
      Chunk& chunk = chunks[task];
      const std::size_t first = block * per_chunk, count = std::min(per_chunk, robots - first);
      const std::size_t elements = steps_per_chunk * per_chunk * c;
      chunk.shuffled.assign(elements * sizeof(double), 0);
      // HDF5's shuffle filter: byte b of element e goes to b · elements + e
      for (std::size_t r = 0; r < buffered; ++r) {
        const double* from = &rows[f][(r * robots + first) * c];
        const std::size_t at = r * per_chunk * c;
        for (std::size_t e = 0; e < count * c; ++e) {
          std::uint64_t bits;
          std::memcpy(&bits, from + e, sizeof bits);
          for (std::size_t b = 0; b < sizeof(double); ++b)
            chunk.shuffled[b * elements + at + e] = static_cast<unsigned char>(bits >> (8 * b));
        }
      }
      deflate_planes(chunk.shuffled, elements, chunk.compressed);
    }
  });
  for (std::size_t f = 0; f < fields.size(); ++f) {
    const hsize_t c = static_cast<hsize_t>(fields[f].components), dims[3] = {total, robots, c};
    checked(H5Dset_extent(sets[f].get(), dims), "cannot extend a dataset", kSpoolName);
    for (std::size_t block = 0; block < blocks; ++block) {
      const Chunk& chunk = chunks[f * blocks + block];
      const hsize_t offset[3] = {rows_written, block * per_chunk, 0};
      errno = 0;
      if (H5Dwrite_chunk(sets[f].get(), H5P_DEFAULT, 0, offset, chunk.compressed.size(), chunk.compressed.data()) < 0)
        throw_write_error("cannot write " + kSpoolName);
    }
    rows[f].clear();
  }
  // step and t, through the library's own filters
  const hsize_t count = buffered;
  Handle memory{H5Screate_simple(1, &count, nullptr), H5Sclose};
  for (auto [set, type, data] : {std::tuple{step_set.get(), H5T_NATIVE_INT64, static_cast<const void*>(steps.data())},
                                 std::tuple{time_set.get(), H5T_NATIVE_DOUBLE, static_cast<const void*>(times.data())}}) {
    checked(H5Dset_extent(set, &total), "cannot extend a dataset", kSpoolName);
    Handle space{H5Dget_space(set), H5Sclose};
    H5Sselect_hyperslab(space.get(), H5S_SELECT_SET, &rows_written, nullptr, &count, nullptr);
    checked(H5Dwrite(set, type, memory.get(), space.get(), H5P_DEFAULT, data), "cannot write a dataset",
            kSpoolName);
  }
  steps.clear();
  times.clear();
  rows_written = total;
}

TrajectoryHdf5Writer::TrajectoryHdf5Writer(const World& world, std::int64_t every) : file_(std::make_unique<File>()) {
  File& f = *file_;
  f.robots = world.robots.size();
  std::tie(f.per_chunk, f.steps_per_chunk) = chunk_shape(f.robots);
  f.blocks = std::max<std::size_t>(1, (f.robots + f.per_chunk - 1) / f.per_chunk);
  f.every = every;
  f.last_step = world.time.steps;
  f.speed_stored = !speed_is_velocity_norm(world);
  f.fields = {kPosition, kVelocity, kHeading};
  if (f.speed_stored) f.fields.push_back(kSpeed);
  f.fields.push_back(kControl);
  f.sets.resize(f.fields.size());
  f.rows.resize(f.fields.size());
  f.create(world);
}

TrajectoryHdf5Writer::~TrajectoryHdf5Writer() = default;

bool TrajectoryHdf5Writer::reads_headings(std::int64_t step) const {
  return step % file_->every == 0 || step == file_->last_step;
}

void TrajectoryHdf5Writer::observe(const State& s, const Controls& u) {
  File& f = *file_;
  if (!f.file.valid()) throw std::logic_error("trajectory.h5 was already written");
  if (!reads_headings(s.step)) return;  // not a recorded step
  const std::size_t n = f.robots;
  // (T, N, 2) fields: the two columns interleaved, robot by robot
  auto pairs = [n](std::vector<double>& into, const auto& a, const auto& b) {
    for (std::size_t i = 0; i < n; ++i) into.insert(into.end(), {a[i], b[i]});
  };
  pairs(f.rows[0], s.x, s.y);
  pairs(f.rows[1], s.vx, s.vy);
  f.rows[2].insert(f.rows[2].end(), s.heading.begin(), s.heading.end());
  if (f.speed_stored) {
    f.rows[3].insert(f.rows[3].end(), s.speed.begin(), s.speed.end());
  } else {
    // what readers will recompute must be what the run had
    for (std::size_t i = 0; i < n; ++i)
      if (std::bit_cast<std::uint64_t>(s.speed[i]) != std::bit_cast<std::uint64_t>(norm({s.vx[i], s.vy[i]})))
        throw std::logic_error("trajectory.h5: robot " + std::to_string(i) + "'s speed at step " +
                               std::to_string(s.step) + " is not the norm of its velocity");
  }
  pairs(f.rows.back(), u.ux, u.uy);
  f.steps.push_back(s.step);
  f.times.push_back(s.time);
  if (f.steps.size() == f.steps_per_chunk) f.flush();
}

void TrajectoryHdf5Writer::copy_to(const fs::path& target, CancelFlag cancel) {
  File& f = *file_;
  if (!f.file.valid()) throw std::logic_error("trajectory.h5 was already written");
  f.flush();
  // everything on disk before the close, so that a full disk fails here, with the file still
  // whole in the library's hands (discarded cleanly), not half-way through closing it
  errno = 0;
  if (H5Fflush(f.file.get(), H5F_SCOPE_GLOBAL) < 0) {
    f.discard();
    throw_write_error("cannot complete " + kSpoolName);
  }
  f.step_set.reset();
  f.time_set.reset();
  for (Handle& set : f.sets) set.reset();
  if (!f.file.reset()) throw std::runtime_error("cannot complete " + kSpoolName);
  f.spool->copy_to(target, cancel);
}

}  // namespace swarmbox
