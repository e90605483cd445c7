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
// snapshots already on disk. A snapshot that also holds /gas (io/gas_fields.hpp) adds a step to a
// second temporal collection, `gas`, in the same Domain: a 3DCoRectMesh of the gas cells (origin and
// spacing from /gas) with cell attributes void_fraction, pressure, density (scalars) and
// interstitial_velocity, superficial_velocity (vectors) and one tracer_<name> scalar per tracer
// (io/tracer_fields.hpp), so ParaView shows particles and fields together.
// Reference: XDMF model and format, https://www.xdmf.org/index.php/XDMF_Model_and_Format
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace freeboard::io {

class XdmfSeries {
 public:
  // The gas grid of a snapshot, as /gas describes it.
  struct GasGrid {
    std::vector<std::int64_t> cells;           // nx, ny, nz
    std::vector<double> origin, spacing;       // x, y, z [m]
    std::vector<std::string> tracers;          // names of the tracer_<name> fields
  };

  // `index_path` is the .xmf file to maintain, e.g. "output/particles.xmf".
  explicit XdmfSeries(std::filesystem::path index_path);

  // Adds a snapshot file already written by write_particle_snapshot (with or without /gas) and
  // rewrites the index.
  void add_snapshot(const std::filesystem::path& snapshot_path);

  const std::filesystem::path& path() const { return m_path; }
  std::size_t n_snapshots() const { return m_snapshots.size(); }

 private:
  struct SnapshotEntry {
    double time = 0.0;        // [s]
    std::string file_name;    // relative to the index file's directory
    std::int64_t count = 0;   // particles
    bool has_gas = false;
    GasGrid gas;
  };

  void rewrite() const;

  std::filesystem::path m_path;
  std::vector<SnapshotEntry> m_snapshots;
};

}  // namespace freeboard::io
