// XDMF index of the particle snapshots, so that ParaView or VisIt open the whole run as one time series.
//
// XDMF (eXtensible Data Model and Format, version 3) separates light XML metadata from heavy data kept
// in HDF5. The index is a temporal collection with one Polyvertex grid per snapshot: points at
// /particles/position, vertex list /particles/polyvertex_connectivity, point attributes id, species,
// radius (scalars) and velocity, angular_velocity (vectors), each pointing into its snapshot file by a
// file name relative to the index file, so that the output folder can be moved as a whole. The index
// is rewritten atomically (io/atomic_file.hpp) after every added snapshot, so the .xmf on disk always
// describes complete files only.
//
// The time and particle count of a snapshot are read from its own /particles attributes, never passed
// separately, so the index cannot disagree with the data; after a restart the caller can re-add the
// snapshots already on disk. Cell fields of the gas grid will be a second temporal collection in the
// same Domain (a later issue), written by `rewrite` next to the particle collection.
// Reference: XDMF model and format, https://www.xdmf.org/index.php/XDMF_Model_and_Format
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace freeboard::io {

class XdmfSeries {
 public:
  // `index_path` is the .xmf file to maintain, e.g. "output/particles.xmf".
  explicit XdmfSeries(std::filesystem::path index_path);

  // Adds a particle snapshot file already written by write_particle_snapshot and rewrites the index.
  void add_particle_snapshot(const std::filesystem::path& snapshot_path);

  const std::filesystem::path& path() const { return m_path; }
  std::size_t n_particle_snapshots() const { return m_particle_snapshots.size(); }

 private:
  struct ParticleSnapshotEntry {
    double time = 0.0;        // [s]
    std::string file_name;    // relative to the index file's directory
    std::int64_t count = 0;   // particles
  };

  void rewrite() const;

  std::filesystem::path m_path;
  std::vector<ParticleSnapshotEntry> m_particle_snapshots;
};

}  // namespace freeboard::io
