// XDMF index of a run's HDF5 files, so that ParaView or VisIt open the whole run as one time series.
//
// XDMF (eXtensible Data Model and Format, version 3) separates light XML metadata from heavy data kept
// in HDF5. An index is one temporal collection with one entry per file, each pointing into its file by
// a name relative to the index file, so that the output folder can be moved as a whole. Two kinds:
//   - snapshots (particles.xmf): a Polyvertex grid per snapshot: points at /particles/position, vertex
//     list /particles/polyvertex_connectivity, point attributes id, species, radius (scalars) and
//     velocity, angular_velocity (vectors). A snapshot that also holds /gas (io/gas_fields.hpp) is a
//     spatial collection of two grids at its time, `particles` (as above) and `gas`, so ParaView shows
//     particles and fields together as two blocks;
//   - gas frames (gas.xmf): the `gas` grid of each frame alone.
// The gas grid is a 3DCoRectMesh of the gas cells (origin and spacing from /gas) with cell attributes
// void_fraction, pressure, density (scalars), interstitial_velocity, superficial_velocity and, where the
// file has it, particle_velocity (vectors), and one tracer_<name> scalar per tracer (io/tracer_fields.hpp).
//
// The index grows by appending (io/appended_text_file.hpp): each added file writes its entry and the
// closing tags, whatever the count, and the file on disk is a complete index after every add. The time
// and sizes of an entry are read from its own file (/particles or /gas attributes), never passed
// separately, so the index cannot disagree with the data. `rebuild` writes the index whole from a list
// of files: a resumed run starts with the files up to its checkpoint, which also repairs an entry cut
// off by a kill. Appending files one by one and rebuilding from the same files give the same bytes.
// Reference: XDMF model and format, https://www.xdmf.org/index.php/XDMF_Model_and_Format
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "io/appended_text_file.hpp"

namespace freeboard::io {

class XdmfSeries {
 public:
  enum class Content { snapshots, gas_frames };

  // The gas grid of a file, as /gas describes it.
  struct GasGrid {
    std::vector<std::int64_t> cells;      // nx, ny, nz
    std::vector<double> origin, spacing;  // x, y, z [m]
    std::vector<std::string> tracers;     // names of the tracer_<name> fields
    bool has_particle_velocity = false;
  };

  // `index_path` is the .xmf file to maintain, e.g. "output/particles.xmf".
  explicit XdmfSeries(std::filesystem::path index_path, Content content = Content::snapshots);

  // Appends the entry of a file already written (a snapshot by write_particle_snapshot, with or without
  // /gas; a gas frame with /gas). Throws IoError, keeping the index, when the file cannot be read.
  void add_snapshot(const std::filesystem::path& file_path);
  // Writes the index whole with the entries of `file_paths`, in order, replacing what is on disk.
  void rebuild(std::span<const std::filesystem::path> file_paths);

  // `rebuild` from the files of `directory` numbered 0 .. n_files - 1 by `file_name` that exist (a
  // resumed run's snapshots or gas frames up to its checkpoint); nothing when none exists.
  void rebuild_from_numbered(const std::filesystem::path& directory, std::int64_t n_files,
                             std::string (*file_name)(std::int64_t));

  const std::filesystem::path& path() const { return m_file.path(); }
  std::size_t n_snapshots() const { return m_n_entries; }
  // Bytes written to the index so far (the cost of the appends).
  std::uintmax_t bytes_written() const { return m_file.bytes_written(); }

 private:
  std::string entry_text(const std::filesystem::path& file_path) const;

  Content m_content;
  AppendedTextFile m_file;
  std::size_t m_n_entries = 0;
};

}  // namespace freeboard::io
