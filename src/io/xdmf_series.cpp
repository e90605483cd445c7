// XDMF index of the particle snapshots: see xdmf_series.hpp.
#include "io/xdmf_series.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <string_view>
#include <type_traits>
#include <ostream>
#include <sstream>
#include <system_error>
#include <utility>

#include "core/error.hpp"
#include "io/hdf5_attribute.hpp"
#include "io/hdf5_dataset.hpp"
#include "io/hdf5_file.hpp"
#include "io/particle_snapshot.hpp"

namespace freeboard::io {

namespace {

// The shortest decimal text that reads back as the same double, so the times in the index are exact.
std::string exact_decimal(double value) {
  char text[64];
  const std::to_chars_result result = std::to_chars(text, text + sizeof(text), value);
  FREEBOARD_ASSERT(result.ec == std::errc());
  return std::string(text, result.ptr);
}

std::string xml_escaped(const std::string& text) {
  static constexpr std::array<std::pair<char, std::string_view>, 5> entities = {
      {{'&', "&amp;"}, {'<', "&lt;"}, {'>', "&gt;"}, {'"', "&quot;"}, {'\'', "&apos;"}}};
  std::string escaped;
  for (const char character : text) {
    const auto entity = std::find_if(entities.begin(), entities.end(),
                                     [character](const auto& pair) { return pair.first == character; });
    if (entity == entities.end()) escaped += character;
    else escaped += entity->second;
  }
  return escaped;
}

// How a stored dataset is described to an XDMF reader.
struct HeavyData {
  const char* dataset;      // below /particles
  const char* number_type;  // XDMF NumberType
  int precision;            // bytes per number
  bool is_vector;           // N x 3 instead of N
};

void write_data_item(std::ostream& out, const std::string& indent, const std::string& file_name, std::int64_t count,
                     const HeavyData& data) {
  out << indent << "<DataItem Dimensions=\"" << count << (data.is_vector ? " 3" : "") << "\" NumberType=\""
      << data.number_type << "\" Precision=\"" << data.precision << "\" Format=\"HDF\">" << xml_escaped(file_name)
      << ":/particles/" << data.dataset << "</DataItem>\n";
}

// The three numbers of a grid triple in XDMF's z, y, x order.
template <class Value>
std::string reversed_triple(const std::vector<Value>& xyz) {
  std::string text;
  for (int d = 2; d >= 0; --d) {
    if constexpr (std::is_floating_point_v<Value>) text += exact_decimal(xyz[d]);
    else text += std::to_string(xyz[d]);
    if (d > 0) text += ' ';
  }
  return text;
}

// What one entry describes, read from its file.
struct EntryData {
  double time = 0.0;        // [s]
  std::string file_name;    // relative to the index file's directory
  std::int64_t count = 0;   // particles; 0 for a gas frame
  bool has_forces = false;  // the force datasets of write_particle_forces
  bool has_gas = false;
  XdmfSeries::GasGrid gas;
};

// The particle grid of a snapshot; `indent` is that of its <Grid> tag, `time` empty when the
// enclosing collection carries the time.
void write_particle_grid(std::ostream& out, const std::string& indent, const std::string& grid_name,
                         const std::string& time, const EntryData& entry) {
  static constexpr HeavyData position = {"position", "Float", 8, true};
  static constexpr HeavyData connectivity = {"polyvertex_connectivity", "UInt", 4, false};
  static constexpr HeavyData attributes[] = {{"id", "UInt", 4, false},
                                             {"species", "UInt", 2, false},
                                             {"radius", "Float", 8, false},
                                             {"velocity", "Float", 8, true},
                                             {"angular_velocity", "Float", 8, true}};
  const std::string inner = indent + "  ", data = indent + "    ";
  out << indent << "<Grid Name=\"" << xml_escaped(grid_name) << "\" GridType=\"Uniform\">\n";
  if (!time.empty()) out << inner << "<Time Value=\"" << time << "\" />\n";
  out << inner << "<Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << entry.count
      << "\" NodesPerElement=\"1\">\n";
  write_data_item(out, data, entry.file_name, entry.count, connectivity);
  out << inner << "</Topology>\n" << inner << "<Geometry GeometryType=\"XYZ\">\n";
  write_data_item(out, data, entry.file_name, entry.count, position);
  out << inner << "</Geometry>\n";
  std::vector<HeavyData> listed(std::begin(attributes), std::end(attributes));
  if (entry.has_forces)
    for (const char* dataset : particle_force_datasets) listed.push_back({dataset, "Float", 8, true});
  for (const HeavyData& attribute : listed) {
    out << inner << "<Attribute Name=\"" << attribute.dataset << "\" AttributeType=\""
        << (attribute.is_vector ? "Vector" : "Scalar") << "\" Center=\"Node\">\n";
    write_data_item(out, data, entry.file_name, entry.count, attribute);
    out << inner << "</Attribute>\n";
  }
  out << indent << "</Grid>\n";
}

// The gas grid of a file, with the same indent and time conventions.
void write_gas_grid(std::ostream& out, const std::string& indent, const std::string& grid_name, const std::string& time,
                    const EntryData& entry) {
  const XdmfSeries::GasGrid& gas = entry.gas;
  const std::vector<std::int64_t> nodes = {gas.cells[0] + 1, gas.cells[1] + 1, gas.cells[2] + 1};
  const std::string cell_dimensions = reversed_triple(gas.cells);
  const std::string inner = indent + "  ", data = indent + "    ";
  out << indent << "<Grid Name=\"" << xml_escaped(grid_name) << "\" GridType=\"Uniform\">\n";
  if (!time.empty()) out << inner << "<Time Value=\"" << time << "\" />\n";
  out << inner << "<Topology TopologyType=\"3DCoRectMesh\" Dimensions=\"" << reversed_triple(nodes) << "\" />\n"
      << inner << "<Geometry GeometryType=\"ORIGIN_DXDYDZ\">\n"
      << data << "<DataItem Dimensions=\"3\" NumberType=\"Float\" Precision=\"8\" Format=\"XML\">"
      << reversed_triple(gas.origin) << "</DataItem>\n"
      << data << "<DataItem Dimensions=\"3\" NumberType=\"Float\" Precision=\"8\" Format=\"XML\">"
      << reversed_triple(gas.spacing) << "</DataItem>\n"
      << inner << "</Geometry>\n";
  std::vector<std::pair<std::string, bool>> attributes = {{"void_fraction", false},
                                                          {"pressure", false},
                                                          {"density", false},
                                                          {"interstitial_velocity", true},
                                                          {"superficial_velocity", true}};
  if (gas.has_particle_velocity) attributes.emplace_back("particle_velocity", true);
  for (const std::string& tracer : gas.tracers) attributes.emplace_back("tracer_" + tracer, false);
  for (const auto& [dataset, is_vector] : attributes) {
    out << inner << "<Attribute Name=\"" << dataset << "\" AttributeType=\"" << (is_vector ? "Vector" : "Scalar")
        << "\" Center=\"Cell\">\n"
        << data << "<DataItem Dimensions=\"" << cell_dimensions << (is_vector ? " 3" : "")
        << "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << xml_escaped(entry.file_name) << ":/gas/"
        << dataset << "</DataItem>\n"
        << inner << "</Attribute>\n";
  }
  out << indent << "</Grid>\n";
}

// The /gas grid description of an open file.
XdmfSeries::GasGrid read_gas_grid(const File& file) {
  const Group gas = file.root().open_group("gas");
  XdmfSeries::GasGrid grid{read_int64_dataset(gas, "cells"),
                           read_double_dataset(gas, "origin"),
                           read_double_dataset(gas, "spacing"),
                           {},
                           gas.has("particle_velocity")};
  if (gas.has("tracer_names")) grid.tracers = read_string_array_dataset(gas, "tracer_names");
  FREEBOARD_CHECK(grid.cells.size() == 3 && grid.origin.size() == 3 && grid.spacing.size() == 3, IoError,
                  "HDF5 " << gas.describe() << " does not describe a 3D grid (cells, origin, spacing)");
  return grid;
}

EntryData read_entry(const std::filesystem::path& file_path, XdmfSeries::Content content) {
  EntryData entry;
  const File file = File::open_read_only(file_path);
  if (content == XdmfSeries::Content::snapshots) {
    const Group particles = file.root().open_group("particles");
    entry.time = read_double_attribute(particles, "time");
    entry.count = read_int64_attribute(particles, "count");
    entry.has_forces = particles.has(particle_force_datasets[0]);
  } else {
    entry.time = read_double_attribute(file.root().open_group("gas"), "time");
  }
  entry.has_gas = file.root().has("gas");
  if (entry.has_gas) entry.gas = read_gas_grid(file);
  return entry;
}

std::string collection_head(XdmfSeries::Content content) {
  return std::string("<?xml version=\"1.0\" ?>\n") + "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n" +
         "<Xdmf Version=\"3.0\">\n" + "  <Domain>\n" + "    <Grid Name=\"" +
         (content == XdmfSeries::Content::snapshots ? "particles" : "gas") +
         "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
}

constexpr const char* collection_tail = "    </Grid>\n  </Domain>\n</Xdmf>\n";

}  // namespace

XdmfSeries::XdmfSeries(std::filesystem::path index_path, Content content)
    : m_content(content), m_file(std::move(index_path), collection_head(content), collection_tail) {}

std::string XdmfSeries::entry_text(const std::filesystem::path& file_path) const {
  EntryData entry = read_entry(file_path, m_content);
  FREEBOARD_CHECK(m_content == Content::snapshots || entry.has_gas, IoError,
                  "gas frame '" << file_path.string() << "' has no /gas");
  const std::filesystem::path directory = path().parent_path().empty() ? "." : path().parent_path();
  std::error_code error;
  entry.file_name = std::filesystem::relative(file_path, directory, error).generic_string();
  FREEBOARD_CHECK(!error && !entry.file_name.empty(), IoError,
                  "cannot express '" << file_path.string() << "' relative to the XDMF index directory '"
                                     << directory.string() << "'");
  const std::string grid_name = std::filesystem::path(entry.file_name).stem().string();
  const std::string time = exact_decimal(entry.time);
  std::ostringstream out;
  if (m_content == Content::gas_frames) {
    write_gas_grid(out, "      ", grid_name, time, entry);
  } else if (!entry.has_gas) {
    write_particle_grid(out, "      ", grid_name, time, entry);
  } else {
    out << "      <Grid Name=\"" << xml_escaped(grid_name) << "\" GridType=\"Collection\" CollectionType=\"Spatial\">\n"
        << "        <Time Value=\"" << time << "\" />\n";
    write_particle_grid(out, "        ", "particles", "", entry);
    write_gas_grid(out, "        ", "gas", "", entry);
    out << "      </Grid>\n";
  }
  return out.str();
}

void XdmfSeries::add_snapshot(const std::filesystem::path& file_path) {
  m_file.append(entry_text(file_path));
  ++m_n_entries;
}

void XdmfSeries::rebuild(std::span<const std::filesystem::path> file_paths) {
  std::vector<std::string> entries;
  for (const std::filesystem::path& file_path : file_paths) entries.push_back(entry_text(file_path));
  m_file.rewrite(entries);
  m_n_entries = entries.size();
}

void XdmfSeries::rebuild_from_numbered(const std::filesystem::path& directory, std::int64_t n_files,
                                       std::string (*file_name)(std::int64_t)) {
  std::vector<std::filesystem::path> kept;
  for (std::int64_t k = 0; k < n_files; ++k) {
    const auto path = directory / file_name(k);
    if (std::filesystem::exists(path)) kept.push_back(path);
  }
  if (!kept.empty()) rebuild(kept);
}

}  // namespace freeboard::io
