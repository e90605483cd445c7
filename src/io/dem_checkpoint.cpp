// DEM checkpoints: see dem_checkpoint.hpp.
#include "io/dem_checkpoint.hpp"

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/hdf5_attribute.hpp"
#include "io/hdf5_dataset.hpp"

namespace freeboard::io {

namespace {

Annotation per_particle(const char* unit) { return {.unit = unit, .location = "particle"}; }
Annotation per_contact(const char* unit) { return {.unit = unit, .location = "contact"}; }

// history level 0 holds step n-1, level 1 step n-2 (dem/particles.hpp).
std::string history_name(const char* quantity, int level) {
  return std::string(quantity) + "_n_minus_" + std::to_string(level + 1);
}

void check_rows(std::size_t n_rows, std::size_t expected, const Group& group, const std::string& name) {
  FREEBOARD_CHECK(n_rows == expected, IoError,
                  "HDF5 dataset " << group.describe(name) << " has " << n_rows << " rows, expected " << expected);
}

std::size_t read_count(const Group& group) {
  const std::int64_t count = read_int64_attribute(group, "count");
  FREEBOARD_CHECK(count >= 0, IoError, "HDF5 " << group.describe() << " has count = " << count << " < 0");
  return std::size_t(count);
}

void write_history(const Group& particles_group, const dem::MultistepHistory& history) {
  const Group group = particles_group.create_group("history");
  for (int level = 0; level < 2; ++level) {
    write_dataset(group, history_name("velocity", level), history.velocity[level], per_particle("m/s"));
    write_dataset(group, history_name("acceleration", level), history.acceleration[level], per_particle("m/s^2"));
    write_dataset(group, history_name("angular_acceleration", level), history.angular_acceleration[level],
                  per_particle("rad/s^2"));
  }
}

// History and forcing arrays are either allocated for every particle or not at all (before the first
// step, or without gas).
std::vector<Vec3> read_all_or_no_rows(const Group& group, const std::string& name, std::size_t count) {
  std::vector<Vec3> values = read_vec3_dataset(group, name);
  FREEBOARD_CHECK(values.empty() || values.size() == count, IoError,
                  "HDF5 dataset " << group.describe(name) << " has " << values.size() << " rows, expected 0 or "
                                  << count);
  return values;
}

dem::MultistepHistory read_history(const Group& particles_group, std::size_t count) {
  const Group group = particles_group.open_group("history");
  dem::MultistepHistory history;
  for (int level = 0; level < 2; ++level) {
    history.velocity[level] = read_all_or_no_rows(group, history_name("velocity", level), count);
    history.acceleration[level] = read_all_or_no_rows(group, history_name("acceleration", level), count);
    history.angular_acceleration[level] =
        read_all_or_no_rows(group, history_name("angular_acceleration", level), count);
  }
  return history;
}

// The gas forcing held over the DEM sub-steps (empty in a particle-only run).
void write_forcing(const Group& particles_group, const dem::LinearForcing& forcing) {
  const Group group = particles_group.create_group("forcing");
  write_dataset(group, "coefficient", forcing.coefficient, per_particle("kg/s"));
  write_dataset(group, "velocity", forcing.velocity, per_particle("m/s"));
  write_dataset(group, "force", forcing.force, per_particle("N"));
}

// Checkpoints written before the coupled model carry no forcing: read as empty.
dem::LinearForcing read_forcing(const Group& particles_group, std::size_t count) {
  dem::LinearForcing forcing;
  if (!particles_group.has("forcing")) return forcing;
  const Group group = particles_group.open_group("forcing");
  forcing.coefficient = read_double_dataset(group, "coefficient");
  FREEBOARD_CHECK(forcing.coefficient.empty() || forcing.coefficient.size() == count, IoError,
                  "HDF5 dataset " << group.describe("coefficient") << " has " << forcing.coefficient.size()
                                  << " rows, expected 0 or " << count);
  forcing.velocity = read_all_or_no_rows(group, "velocity", count);
  forcing.force = read_all_or_no_rows(group, "force", count);
  FREEBOARD_CHECK(forcing.velocity.size() == forcing.coefficient.size() &&
                      forcing.force.size() == forcing.coefficient.size(),
                  IoError, "HDF5 group " << group.describe() << " has forcing arrays of different lengths");
  return forcing;
}

// How the particle kinematics and the springs are stored: exactly (a checkpoint), or compressed with
// the kinematics and springs in single precision and without forces and histories (a compact one).
enum class Storage { exact, compact };

void write_vec3s(const Group& group, const std::string& name, std::span<const Vec3> values, Storage storage,
                 const Annotation& annotation) {
  if (storage == Storage::exact) write_dataset(group, name, values, annotation);
  else write_single_precision_dataset(group, name, values, annotation);
}

std::vector<Vec3> read_vec3s(const Group& group, const std::string& name, Storage storage, std::size_t count) {
  std::vector<Vec3> values =
      storage == Storage::exact ? read_vec3_dataset(group, name) : read_single_precision_vec3_dataset(group, name);
  check_rows(values.size(), count, group, name);
  return values;
}

template <class Value>
void write_values(const Group& group, const std::string& name, const std::vector<Value>& values, Storage storage,
                  const Annotation& annotation) {
  if (storage == Storage::exact) write_dataset(group, name, values, annotation);
  else write_compressed_dataset(group, name, values, annotation);
}

void write_particles(const Group& checkpoint, const dem::Particles& particles, Storage storage) {
  const Group group = checkpoint.create_group("particles");
  write_int64_attribute(group, "count", std::int64_t(particles.size()));
  write_int64_attribute(group, "n_history_levels", storage == Storage::exact ? particles.n_history_levels : 0);
  write_values(group, "id", particles.id, storage, per_particle("1"));
  write_values(group, "species", particles.species, storage, per_particle("1"));
  write_values(group, "radius", particles.radius, storage, per_particle("m"));
  write_values(group, "mass", particles.mass, storage, per_particle("kg"));
  // Only where some particle is frozen, so that the checkpoint of a bed without any keeps its layout.
  if (particles.has_frozen()) {
    const std::vector<std::uint16_t> frozen(particles.frozen.begin(), particles.frozen.end());
    write_values(group, "frozen", frozen, storage, per_particle("1"));
  }
  write_vec3s(group, "position", particles.position, storage, per_particle("m"));
  write_vec3s(group, "velocity", particles.velocity, storage, per_particle("m/s"));
  write_vec3s(group, "angular_velocity", particles.angular_velocity, storage, per_particle("rad/s"));
  if (storage == Storage::compact) return;
  write_dataset(group, "force", particles.force, per_particle("N"));
  write_dataset(group, "torque", particles.torque, per_particle("N m"));
  write_history(group, particles.history);
  write_forcing(group, particles.forcing);
}

dem::Particles read_particles(const Group& checkpoint, Storage storage) {
  const Group group = checkpoint.open_group("particles");
  const std::size_t count = read_count(group);
  dem::Particles particles;
  const std::int64_t n_history_levels = read_int64_attribute(group, "n_history_levels");
  FREEBOARD_CHECK(n_history_levels >= 0 && n_history_levels <= 2, IoError,
                  "HDF5 " << group.describe() << " has n_history_levels = " << n_history_levels
                          << ", expected 0, 1 or 2");
  particles.n_history_levels = int(n_history_levels);
  particles.id = read_uint32_dataset(group, "id");
  check_rows(particles.id.size(), count, group, "id");
  particles.species = read_uint16_dataset(group, "species");
  check_rows(particles.species.size(), count, group, "species");
  particles.radius = read_double_dataset(group, "radius");
  check_rows(particles.radius.size(), count, group, "radius");
  particles.mass = read_double_dataset(group, "mass");
  check_rows(particles.mass.size(), count, group, "mass");
  if (group.has("frozen")) {
    const std::vector<std::uint16_t> frozen = read_uint16_dataset(group, "frozen");
    check_rows(frozen.size(), count, group, "frozen");
    particles.frozen.assign(frozen.begin(), frozen.end());
  }
  particles.position = read_vec3s(group, "position", storage, count);
  particles.velocity = read_vec3s(group, "velocity", storage, count);
  particles.angular_velocity = read_vec3s(group, "angular_velocity", storage, count);
  if (storage == Storage::compact) {
    // Not kept: the forces are recomputed before the first step (forces_are_current = 0).
    particles.force.assign(count, Vec3{});
    particles.torque.assign(count, Vec3{});
    return particles;
  }
  particles.force = read_vec3s(group, "force", storage, count);
  particles.torque = read_vec3s(group, "torque", storage, count);
  particles.history = read_history(group, count);
  particles.forcing = read_forcing(group, count);
  return particles;
}

void write_contacts(const Group& checkpoint, std::span<const dem::ContactRecord> contacts, Storage storage) {
  const Group group = checkpoint.create_group("contacts");
  std::vector<dem::ParticleId> first;
  std::vector<dem::ParticleId> second;
  std::vector<Vec3> tangential_displacement;
  first.reserve(contacts.size());
  second.reserve(contacts.size());
  tangential_displacement.reserve(contacts.size());
  for (const dem::ContactRecord& contact : contacts) {
    first.push_back(contact.first);
    second.push_back(contact.second);
    tangential_displacement.push_back(contact.tangential_displacement);
  }
  write_int64_attribute(group, "count", std::int64_t(contacts.size()));
  write_values(group, "first", first, storage, per_contact("1"));
  write_values(group, "second", second, storage, per_contact("1"));
  write_vec3s(group, "tangential_displacement", tangential_displacement, storage, per_contact("m"));
}

std::vector<dem::ContactRecord> read_contacts(const Group& checkpoint, Storage storage) {
  const Group group = checkpoint.open_group("contacts");
  const std::size_t count = read_count(group);
  const std::vector<dem::ParticleId> first = read_uint32_dataset(group, "first");
  check_rows(first.size(), count, group, "first");
  const std::vector<dem::ParticleId> second = read_uint32_dataset(group, "second");
  check_rows(second.size(), count, group, "second");
  const std::vector<Vec3> tangential_displacement = read_vec3s(group, "tangential_displacement", storage, count);
  std::vector<dem::ContactRecord> contacts(count);
  for (std::size_t k = 0; k < count; ++k) {
    contacts[k] = {first[k], second[k], tangential_displacement[k]};
  }
  return contacts;
}

void write_counters(const Group& checkpoint, const std::map<std::string, std::int64_t>& counters) {
  const Group group = checkpoint.create_group("counters");
  std::vector<std::string> names;
  std::vector<std::int64_t> values;
  for (const auto& [name, value] : counters) {
    names.push_back(name);
    values.push_back(value);
  }
  write_dataset(group, "name", names, {.unit = "1", .location = "global"});
  write_dataset(group, "value", values, {.unit = "1", .location = "global"});
}

std::map<std::string, std::int64_t> read_counters(const Group& checkpoint) {
  const Group group = checkpoint.open_group("counters");
  const std::vector<std::string> names = read_string_array_dataset(group, "name");
  const std::vector<std::int64_t> values = read_int64_dataset(group, "value");
  check_rows(values.size(), names.size(), group, "value");
  std::map<std::string, std::int64_t> counters;
  for (std::size_t k = 0; k < names.size(); ++k) {
    FREEBOARD_CHECK(counters.emplace(names[k], values[k]).second, IoError,
                    "HDF5 dataset " << group.describe("name") << " lists counter '" << names[k] << "' twice");
  }
  return counters;
}

// Floats are stored as N x 3 doubles, which hold every float exactly.
void write_neighbour_reference(const Group& checkpoint, std::span<const float> reference) {
  std::vector<Vec3> rows(reference.size() / 3);
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (int a = 0; a < 3; ++a) rows[i][a] = double(reference[3 * i + a]);
  write_dataset(checkpoint, "neighbour_reference_position", std::span<const Vec3>(rows), per_particle("m"));
}

std::vector<float> read_neighbour_reference(const Group& checkpoint) {
  if (!checkpoint.has("neighbour_reference_position")) return {};
  const std::vector<Vec3> rows = read_vec3_dataset(checkpoint, "neighbour_reference_position");
  std::vector<float> reference(3 * rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (int a = 0; a < 3; ++a) reference[3 * i + a] = float(rows[i][a]);
  return reference;
}

// /checkpoint: the loop state, the particles and the contacts; a compact one says so in `compact` = 1.
Group write_checkpoint_group(const File& file, const dem::Particles& particles,
                             std::span<const dem::ContactRecord> contacts, const TimeLoopState& loop, Storage storage) {
  Group checkpoint = file.root().create_group("checkpoint");
  if (storage == Storage::compact) write_int64_attribute(checkpoint, "compact", 1);
  write_double_attribute(checkpoint, "time", loop.time);
  write_int64_attribute(checkpoint, "step", loop.step);
  write_int64_attribute(checkpoint, "n_steps_since_sort", loop.n_steps_since_sort);
  write_counters(checkpoint, loop.counters);
  write_particles(checkpoint, particles, storage);
  write_contacts(checkpoint, contacts, storage);
  return checkpoint;
}

}  // namespace

void write_dem_checkpoint(const File& file, const dem::Particles& particles,
                          std::span<const dem::ContactRecord> contacts, const TimeLoopState& loop,
                          std::span<const float> neighbour_reference_position) {
  const Group checkpoint = write_checkpoint_group(file, particles, contacts, loop, Storage::exact);
  if (!neighbour_reference_position.empty()) write_neighbour_reference(checkpoint, neighbour_reference_position);
}

void write_compact_dem_checkpoint(const File& file, const dem::Particles& particles,
                                  std::span<const dem::ContactRecord> contacts, const TimeLoopState& loop) {
  write_checkpoint_group(file, particles, contacts, loop, Storage::compact);
}

DemCheckpoint read_dem_checkpoint(const File& file) {
  const Group checkpoint = file.root().open_group("checkpoint");
  DemCheckpoint state;
  state.loop.time = read_double_attribute(checkpoint, "time");
  state.loop.step = read_int64_attribute(checkpoint, "step");
  state.loop.n_steps_since_sort = read_int64_attribute(checkpoint, "n_steps_since_sort");
  state.loop.counters = read_counters(checkpoint);
  state.is_compact = has_attribute(checkpoint.id(), checkpoint.describe(), "compact") &&
                     read_int64_attribute(checkpoint, "compact") == 1;
  const Storage storage = state.is_compact ? Storage::compact : Storage::exact;
  state.particles = read_particles(checkpoint, storage);
  state.contacts = read_contacts(checkpoint, storage);
  if (state.is_compact) {
    // The neighbour list is built afresh around the stored positions (floats already: exact).
    state.neighbour_reference_position.reserve(3 * state.particles.size());
    for (const Vec3& position : state.particles.position)
      for (int a = 0; a < 3; ++a) state.neighbour_reference_position.push_back(float(position[a]));
    return state;
  }
  state.neighbour_reference_position = read_neighbour_reference(checkpoint);
  return state;
}

void write_dem_checkpoint_file(const std::filesystem::path& path, const dem::Particles& particles,
                               std::span<const dem::ContactRecord> contacts, const TimeLoopState& loop,
                               const RunProvenance& provenance, std::span<const float> neighbour_reference_position) {
  write_hdf5_atomically(path, [&](const File& file) {
    write_run_provenance(file, provenance);
    write_dem_checkpoint(file, particles, contacts, loop, neighbour_reference_position);
  });
}

DemCheckpoint read_dem_checkpoint_file(const std::filesystem::path& path) {
  return read_dem_checkpoint(File::open_read_only(path));
}

}  // namespace freeboard::io
