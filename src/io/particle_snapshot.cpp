// Particle snapshots: see particle_snapshot.hpp.
#include "io/particle_snapshot.hpp"

#include <algorithm>
#include <numeric>
#include <vector>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/hdf5_attribute.hpp"
#include "io/hdf5_dataset.hpp"

namespace freeboard::io {

namespace {

Annotation per_particle(const char* unit) { return {.unit = unit, .location = "particle"}; }

// Slots listed in increasing particle id.
std::vector<std::size_t> slots_in_id_order(const dem::Particles& particles) {
  std::vector<std::size_t> slots(particles.size());
  std::iota(slots.begin(), slots.end(), std::size_t(0));
  std::sort(slots.begin(), slots.end(),
            [&](std::size_t a, std::size_t b) { return particles.id[a] < particles.id[b]; });
  return slots;
}

template <typename Value>
std::vector<Value> gathered(const std::vector<Value>& values, const std::vector<std::size_t>& slots) {
  std::vector<Value> result;
  result.reserve(slots.size());
  for (const std::size_t slot : slots) {
    result.push_back(values[slot]);
  }
  return result;
}

// 1 for a frozen particle, else 0, in the order of `slots`.
std::vector<std::uint16_t> frozen_flags(const dem::Particles& particles, const std::vector<std::size_t>& slots) {
  std::vector<std::uint16_t> flags;
  flags.reserve(slots.size());
  for (const std::size_t slot : slots) flags.push_back(particles.is_frozen(slot) ? 1 : 0);
  return flags;
}

void check_length(std::size_t length, std::size_t count, const Group& group, const std::string& name) {
  FREEBOARD_CHECK(length == count, IoError,
                  "HDF5 dataset " << group.describe(name) << " has " << length << " rows, expected count = " << count);
}

// Dataset `name` below `group` read by `read`; throws IoError unless it has `count` rows.
template <class Read>
auto read_rows_of(const Group& group, const std::string& name, std::size_t count, Read read) {
  auto values = read(group, name);
  check_length(values.size(), count, group, name);
  return values;
}

}  // namespace

void write_particle_snapshot(const std::filesystem::path& path, const dem::Particles& particles, double time,
                             std::int64_t step, const RunProvenance& provenance,
                             const std::function<void(const File&)>& also_write) {
  const std::size_t count = particles.size();
  FREEBOARD_ASSERT(particles.species.size() == count && particles.radius.size() == count &&
                   particles.position.size() == count && particles.velocity.size() == count &&
                   particles.angular_velocity.size() == count);
  const std::vector<std::size_t> slots = slots_in_id_order(particles);
  std::vector<std::uint32_t> connectivity(count);
  std::iota(connectivity.begin(), connectivity.end(), std::uint32_t(0));

  write_hdf5_atomically(path, [&](const File& file) {
    write_run_provenance(file, provenance);
    const Group group = file.root().create_group("particles");
    write_double_attribute(group, "time", time);
    write_int64_attribute(group, "step", step);
    write_int64_attribute(group, "count", std::int64_t(count));
    write_dataset(group, "id", gathered(particles.id, slots), per_particle("1"));
    write_dataset(group, "species", gathered(particles.species, slots), per_particle("1"));
    write_dataset(group, "radius", gathered(particles.radius, slots), per_particle("m"));
    write_dataset(group, "mass", gathered(particles.mass, slots), per_particle("kg"));
    write_dataset(group, "frozen", frozen_flags(particles, slots), per_particle("1"));
    write_dataset(group, "position", gathered(particles.position, slots), per_particle("m"));
    write_dataset(group, "velocity", gathered(particles.velocity, slots), per_particle("m/s"));
    write_dataset(group, "angular_velocity", gathered(particles.angular_velocity, slots), per_particle("rad/s"));
    write_dataset(group, "polyvertex_connectivity", connectivity, per_particle("1"));
    if (also_write) also_write(file);
  });
}

void write_particle_forces(const File& file, const dem::Particles& particles, const dem::ForceParts& parts) {
  if (parts.contact.empty()) return;
  const std::size_t count = particles.size();
  FREEBOARD_CHECK(parts.contact.size() == count && parts.wall.size() == count && parts.drag.size() == count &&
                      parts.pressure_gradient.size() == count,
                  IoError, "particle forces: parts of " << parts.contact.size() << " particles for " << count);
  const std::vector<std::size_t> slots = slots_in_id_order(particles);
  const Group group = file.root().open_group("particles");
  const std::vector<Vec3>* arrays[] = {&parts.contact, &parts.wall, &parts.drag, &parts.pressure_gradient};
  for (std::size_t k = 0; k < std::size(arrays); ++k)
    write_dataset(group, particle_force_datasets[k], gathered(*arrays[k], slots), per_particle("N"));
}

ParticleSnapshot read_particle_snapshot(const std::filesystem::path& path) {
  const File file = File::open_read_only(path);
  const Group group = file.root().open_group("particles");
  ParticleSnapshot snapshot;
  snapshot.time = read_double_attribute(group, "time");
  snapshot.step = read_int64_attribute(group, "step");
  const std::int64_t count = read_int64_attribute(group, "count");
  FREEBOARD_CHECK(count >= 0, IoError, "HDF5 " << group.describe() << " has count = " << count << " < 0");

  dem::Particles& particles = snapshot.particles;
  const std::size_t n = std::size_t(count);
  particles.id = read_rows_of(group, "id", n, read_uint32_dataset);
  particles.species = read_rows_of(group, "species", n, read_uint16_dataset);
  particles.radius = read_rows_of(group, "radius", n, read_double_dataset);
  particles.position = read_rows_of(group, "position", n, read_vec3_dataset);
  particles.velocity = read_rows_of(group, "velocity", n, read_vec3_dataset);
  particles.angular_velocity = read_rows_of(group, "angular_velocity", n, read_vec3_dataset);
  snapshot.has_mass = group.has("mass");
  if (snapshot.has_mass) particles.mass = read_rows_of(group, "mass", n, read_double_dataset);
  else particles.mass.assign(n, 0.0);
  if (group.has("frozen")) {
    const std::vector<std::uint16_t> flags = read_rows_of(group, "frozen", n, read_uint16_dataset);
    for (std::size_t i = 0; i < n; ++i)
      if (flags[i] != 0) particles.freeze(i);
  }
  particles.force.assign(n, Vec3{});
  particles.torque.assign(n, Vec3{});
  return snapshot;
}

std::string particle_snapshot_file_name(std::int64_t output_index) {
  FREEBOARD_ASSERT(output_index >= 0);
  std::string number = std::to_string(output_index);
  // Six digits keep the files of a typical run (< 10^6 outputs) in order under a plain name sort.
  if (number.size() < 6) {
    number.insert(0, 6 - number.size(), '0');
  }
  return "particles_" + number + ".h5";
}

}  // namespace freeboard::io
