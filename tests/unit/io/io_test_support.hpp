// Helpers of the io unit tests: the provenance they write, a per-test temporary directory, a particle set with awkward values,
// bitwise comparison of arrays, and a walk over every dataset of an HDF5 file.
#pragma once

#include <hdf5.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "dem/particles.hpp"
#include "io/hdf5_file.hpp"
#include "io/provenance.hpp"

namespace freeboard::testing {

// The provenance the io tests write: a case path and command line of a plain run, `case_text` as the
// stored case and `threads` as its thread count.
inline io::RunProvenance provenance_for_tests(const std::string& case_text, int threads) {
  return {.case_text = case_text,
          .case_path = "case.toml",
          .threads = threads,
          .command_line = "freeboard run case.toml"};
}

// A fresh directory below the system temporary directory, removed with everything in it at scope exit.
class TemporaryDirectory {
 public:
  explicit TemporaryDirectory(const std::string& test_name) {
    std::random_device random;
    m_path = std::filesystem::temp_directory_path() /
             ("freeboard_io_" + test_name + "_" + std::to_string(random()) + std::to_string(random()));
    std::filesystem::create_directories(m_path);
  }
  ~TemporaryDirectory() {
    std::error_code ignored;
    std::filesystem::remove_all(m_path, ignored);
  }
  TemporaryDirectory(const TemporaryDirectory&) = delete;
  TemporaryDirectory& operator=(const TemporaryDirectory&) = delete;

  const std::filesystem::path& path() const { return m_path; }
  std::filesystem::path operator/(const std::string& name) const { return m_path / name; }

 private:
  std::filesystem::path m_path;
};

// Doubles that a lossy or converting round trip would change: signed zero, the smallest subnormal,
// a mid-range subnormal, values near the range limits, infinities, and non-terminating binary fractions.
inline std::vector<double> awkward_doubles() {
  return {1e-300,
          -0.0,
          std::numeric_limits<double>::denorm_min(),
          std::numeric_limits<double>::min() / 3.0,
          std::numeric_limits<double>::max(),
          std::numeric_limits<double>::lowest(),
          std::numeric_limits<double>::infinity(),
          -std::numeric_limits<double>::infinity(),
          0.1,
          1.0 / 3.0,
          std::acos(-1.0),
          std::numeric_limits<double>::epsilon(),
          -1.2345678901234567e-7};
}

inline double awkward(std::size_t k) {
  const std::vector<double> values = awkward_doubles();
  return values[k % values.size()];
}

inline Vec3 awkward_vec3(std::size_t k) { return {{awkward(3 * k), awkward(3 * k + 1), awkward(3 * k + 2)}}; }

// Particle ids that are neither sorted nor contiguous: slot k holds id 7 * ((k * 5) % n) + 3.
inline dem::ParticleId scrambled_id(std::size_t slot, std::size_t n) {
  return dem::ParticleId(7 * ((slot * 5) % n) + 3);
}

// n particles (n coprime with 5) with scrambled ids, every array filled with awkward values, optionally
// with both multistep history levels and the gas forcing filled as well.
inline dem::Particles awkward_particles(std::size_t n, bool with_history) {
  dem::Particles particles;
  for (std::size_t k = 0; k < n; ++k) {
    particles.id.push_back(scrambled_id(k, n));
    particles.species.push_back(std::uint16_t(k % 3 == 0 ? 65535 : k % 3));
    particles.radius.push_back(awkward(k + 1));
    particles.mass.push_back(awkward(k + 2));
    particles.position.push_back(awkward_vec3(k + 3));
    particles.velocity.push_back(awkward_vec3(k + 4));
    particles.angular_velocity.push_back(awkward_vec3(k + 5));
    particles.force.push_back(awkward_vec3(k + 6));
    particles.torque.push_back(awkward_vec3(k + 7));
  }
  if (with_history) {
    for (int level = 0; level < 2; ++level) {
      for (std::size_t k = 0; k < n; ++k) {
        particles.history.velocity[level].push_back(awkward_vec3(k + 8 + level));
        particles.history.acceleration[level].push_back(awkward_vec3(k + 10 + level));
        particles.history.angular_acceleration[level].push_back(awkward_vec3(k + 12 + level));
      }
    }
    particles.n_history_levels = 2;
    for (std::size_t k = 0; k < n; ++k) {
      particles.forcing.coefficient.push_back(awkward(k + 14));
      particles.forcing.velocity.push_back(awkward_vec3(k + 15));
      particles.forcing.force.push_back(awkward_vec3(k + 16));
    }
  }
  return particles;
}

// n particles with ordinary finite values (exact == comparison must hold), ids 100 + slot.
inline dem::Particles ordinary_particles(std::size_t n) {
  dem::Particles particles;
  for (std::size_t k = 0; k < n; ++k) {
    const double x = double(k);
    particles.id.push_back(dem::ParticleId(100 + k));
    particles.species.push_back(std::uint16_t(k % 2));
    particles.radius.push_back(0.5e-3 + 1e-6 * x);
    particles.mass.push_back(1.3e-6);
    particles.position.push_back({{0.001 * x, 0.1 + 0.002 * x, -0.003 * x}});
    particles.velocity.push_back({{0.1 * x, -0.2, 1.0 / (x + 3.0)}});
    particles.angular_velocity.push_back({{3.0, -x, 0.7 * x}});
    particles.force.push_back({{0.0, -9.81e-6, 0.0}});
    particles.torque.push_back({{0.0, 0.0, 1e-9}});
  }
  return particles;
}

// Byte-for-byte equality of two arrays: distinguishes -0.0 from 0.0 and compares NaN payloads.
template <typename Value>
bool same_bits(const std::vector<Value>& a, const std::vector<Value>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(Value)) == 0);
}

struct DatasetAnnotationCheck {
  int n_datasets = 0;
  std::vector<std::string> missing;  // "<path>: unit" for every dataset lacking an attribute
};

// Visits every link of the file and records each dataset that lacks a `unit` or `location` attribute.
inline DatasetAnnotationCheck check_dataset_annotations(const io::File& file) {
  DatasetAnnotationCheck check;
  const auto visit = [](hid_t group, const char* name, const H5L_info_t*, void* data) -> herr_t {
    auto& result = *static_cast<DatasetAnnotationCheck*>(data);
    const hid_t object = H5Oopen(group, name, H5P_DEFAULT);
    if (object < 0) {
      return -1;
    }
    if (H5Iget_type(object) == H5I_DATASET) {
      ++result.n_datasets;
      for (const char* attribute : {"unit", "location"}) {
        if (H5Aexists(object, attribute) <= 0) {
          result.missing.push_back(std::string(name) + ": " + attribute);
        }
      }
    }
    H5Oclose(object);
    return 0;
  };
  H5Lvisit(file.root().id(), H5_INDEX_NAME, H5_ITER_INC, visit, &check);
  return check;
}

inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace freeboard::testing
