// trajectory.h5 read back (compare, merge and the figures of runs written earlier).
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "hdf5_handle.hpp"
#include "swarmbox/outputs/trajectory_hdf5.hpp"
#include "swarmbox/vec2.hpp"

namespace swarmbox {
namespace fs = std::filesystem;
using hdf5::Handle;

namespace {

[[noreturn]] void unreadable(const fs::path& file, const std::string& why) {
  throw std::invalid_argument("cannot read " + file.string() + ": " + why);
}

std::string string_attribute(const fs::path& file, hid_t on, const char* name) {
  if (H5Aexists(on, name) <= 0) unreadable(file, std::string("it has no attribute ") + name +
                                                     " (is it a swarmbox trajectory.h5?)");
  Handle attribute{H5Aopen(on, name, H5P_DEFAULT), H5Aclose};
  Handle type{H5Aget_type(attribute.get()), H5Tclose};
  if (H5Tget_class(type.get()) != H5T_STRING || H5Tis_variable_str(type.get()) <= 0)
    unreadable(file, std::string("its attribute ") + name + " is not text");
  char* text = nullptr;
  if (H5Aread(attribute.get(), type.get(), &text) < 0 || text == nullptr)
    unreadable(file, std::string("its attribute ") + name + " does not read");
  std::string value = text;
  H5free_memory(text);
  return value;
}

struct Dataset {
  Handle set;
  std::vector<hsize_t> dims;
};

Dataset open_dataset(const fs::path& file, hid_t root, const char* name, int rank) {
  if (H5Lexists(root, name, H5P_DEFAULT) <= 0) unreadable(file, std::string("it has no dataset ") + name);
  Dataset d{Handle{H5Dopen2(root, name, H5P_DEFAULT), H5Dclose}, {}};
  if (!d.set.valid()) unreadable(file, std::string("its dataset ") + name + " does not open");
  Handle space{H5Dget_space(d.set.get()), H5Sclose};
  if (H5Sget_simple_extent_ndims(space.get()) != rank)
    unreadable(file, std::string("its dataset ") + name + " is not of rank " + std::to_string(rank));
  d.dims.resize(static_cast<std::size_t>(rank));
  H5Sget_simple_extent_dims(space.get(), d.dims.data(), nullptr);
  return d;
}

// row `row` of a (T, N[, c]) dataset into `out` (N · c numbers)
void read_row(const fs::path& file, const Dataset& d, hsize_t row, std::vector<double>& out) {
  std::vector<hsize_t> start(d.dims.size(), 0), count = d.dims;
  start[0] = row;
  count[0] = 1;
  hsize_t numbers = 1;
  for (std::size_t k = 1; k < count.size(); ++k) numbers *= count[k];
  out.resize(numbers);
  Handle space{H5Dget_space(d.set.get()), H5Sclose};
  H5Sselect_hyperslab(space.get(), H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr);
  Handle memory{H5Screate_simple(1, &numbers, nullptr), H5Sclose};
  if (H5Dread(d.set.get(), H5T_NATIVE_DOUBLE, memory.get(), space.get(), H5P_DEFAULT, out.data()) < 0)
    unreadable(file, "a row of its data does not read (is the file cut short?)");
}

}  // namespace

Record read_trajectory_hdf5(const fs::path& file, const World& world, std::size_t max_samples) {
  return read_trajectory_hdf5(file, TrajectoryShape{world.robots.size(), world.time.steps, speed_is_velocity_norm(world)},
                              max_samples);
}

Record read_trajectory_hdf5(const fs::path& file, const TrajectoryShape& shape, std::size_t max_samples) {
  hdf5::quiet_errors();
  if (!fs::exists(file)) unreadable(file, "there is no such file");
  if (H5Fis_hdf5(file.c_str()) <= 0) unreadable(file, "it is not an HDF5 file");
  Handle h5{H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
  if (!h5.valid()) unreadable(file, "it does not open as HDF5");
  const hid_t root = h5.get();
  const std::string schema = string_attribute(file, root, "schema");
  if (schema != kTrajectoryHdf5Schema && schema != kTrajectoryHdf5SchemaV1)
    unreadable(file, "its schema is " + schema + ", this swarmbox reads " + kTrajectoryHdf5Schema + " and " +
                         kTrajectoryHdf5SchemaV1);
  const std::size_t n = shape.robots;
  const Dataset t = open_dataset(file, root, "t", 1), step = open_dataset(file, root, "step", 1);
  // speed: always in /1; in /2 only where a robot's speed is a state, else ‖velocity‖
  const bool has_speed = schema == kTrajectoryHdf5SchemaV1 || H5Lexists(root, "speed", H5P_DEFAULT) > 0;
  std::vector<Dataset> fields;
  fields.push_back(open_dataset(file, root, "position", 3));
  fields.push_back(open_dataset(file, root, "velocity", 3));
  fields.push_back(open_dataset(file, root, "heading", 2));
  fields.push_back(open_dataset(file, root, "control", 3));
  if (has_speed) fields.push_back(open_dataset(file, root, "speed", 2));
  if (!has_speed && !shape.speed_may_be_velocity_norm)
    unreadable(file, "it has no dataset speed, which the world's unicycles need");
  const hsize_t rows = t.dims[0];
  if (rows == 0) unreadable(file, "it holds no step");
  if (step.dims[0] != rows) unreadable(file, "its datasets t and step differ in length");
  for (const Dataset& d : fields)
    if (d.dims[0] != rows || d.dims[1] != n || (d.dims.size() == 3 && d.dims[2] != 2))
      unreadable(file, "its per-robot datasets are not (" + std::to_string(rows) + ", " + std::to_string(n) +
                           "[, 2]) as the world's " + std::to_string(n) + " robots need");
  // the file's own account of its robots agrees with its datasets and the run's
  if (H5Aexists(root, "robots") > 0) {
    Handle attribute{H5Aopen(root, "robots", H5P_DEFAULT), H5Aclose};
    std::int64_t robots = -1;
    if (H5Aread(attribute.get(), H5T_NATIVE_INT64, &robots) < 0 || robots != static_cast<std::int64_t>(n))
      unreadable(file, "its attribute robots (" + std::to_string(robots) + ") is not the run's " + std::to_string(n) +
                           " robots");
  }
  for (const char* per_robot : {"model", "radius"})
    if (H5Lexists(root, per_robot, H5P_DEFAULT) > 0) {
      Handle set{H5Dopen2(root, per_robot, H5P_DEFAULT), H5Dclose};
      Handle space{H5Dget_space(set.get()), H5Sclose};
      hsize_t dims[4] = {0, 0, 0, 0};
      if (H5Sget_simple_extent_ndims(space.get()) < 1 || H5Sget_simple_extent_dims(space.get(), dims, nullptr) < 1 ||
          dims[0] != n)
        unreadable(file, std::string("its dataset ") + per_robot + " does not hold one entry per robot (" +
                             std::to_string(n) + ")");
    }
  std::vector<double> times(rows), steps(rows);
  if (H5Dread(t.set.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, times.data()) < 0 ||
      H5Dread(step.set.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, steps.data()) < 0)
    unreadable(file, "its datasets t and step do not read");
  // one row per recorded step, in order: a step written twice or out of place is not a run's
  for (hsize_t r = 0; r < rows; ++r) {
    const std::string row = "row " + std::to_string(r) + " of its dataset ";
    if (!(steps[r] >= 0 && steps[r] <= static_cast<double>(shape.last_step)) || steps[r] != std::floor(steps[r]))
      unreadable(file, row + "step is " + std::to_string(steps[r]) + ", not a step from 0 to the run's last, " +
                           std::to_string(shape.last_step));
    if (!std::isfinite(times[r])) unreadable(file, row + "t is not a finite time");
    if (r > 0 && steps[r] <= steps[r - 1])
      unreadable(file, row + "step (" + std::to_string(static_cast<std::int64_t>(steps[r])) +
                           ") does not follow the row before (" + std::to_string(static_cast<std::int64_t>(steps[r - 1])) +
                           "): a step is written twice or out of order");
    if (r > 0 && !(times[r] > times[r - 1]))
      unreadable(file, row + "t does not increase from the row before");
  }
  // the same samples as trajectory.csv's reader keeps: every keep_every-th row and the last
  const std::size_t most = std::max<std::size_t>(2, max_samples);
  const hsize_t keep_every = std::max<hsize_t>(1, (rows - 1 + most - 2) / (most - 1));
  Record record(n);
  State state(n);
  Controls u(n);
  std::vector<double> buffer;
  for (hsize_t r = 0; r < rows; ++r) {
    if (r % keep_every != 0 && r != rows - 1) continue;
    state.step = static_cast<std::int64_t>(steps[r]);
    state.time = times[r];
    read_row(file, fields[0], r, buffer);
    // a run stops at its first non-finite number: a file holding one is not a run's
    if (!std::all_of(buffer.begin(), buffer.end(), [](double v) { return std::isfinite(v); }))
      unreadable(file, "row " + std::to_string(r) + " of its dataset position holds a number that is not finite");
    for (std::size_t i = 0; i < n; ++i) state.x[i] = buffer[2 * i], state.y[i] = buffer[2 * i + 1];
    read_row(file, fields[1], r, buffer);
    for (std::size_t i = 0; i < n; ++i) state.vx[i] = buffer[2 * i], state.vy[i] = buffer[2 * i + 1];
    read_row(file, fields[2], r, buffer);
    std::copy(buffer.begin(), buffer.end(), state.heading.begin());
    if (has_speed) {
      read_row(file, fields[4], r, buffer);
      std::copy(buffer.begin(), buffer.end(), state.speed.begin());
    } else {
      for (std::size_t i = 0; i < n; ++i) state.speed[i] = norm({state.vx[i], state.vy[i]});
    }
    record.observe(state, u);
  }
  return record;
}

}  // namespace swarmbox
