// XDMF index of the particle snapshots: see xdmf_series.hpp.
#include "io/xdmf_series.hpp"

#include <algorithm>
#include <charconv>
#include <type_traits>
#include <ostream>
#include <system_error>
#include <utility>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/hdf5_attribute.hpp"
#include "io/hdf5_dataset.hpp"
#include "io/hdf5_file.hpp"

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
  std::string escaped;
  for (const char character : text) {
    switch (character) {
      case '&': escaped += "&amp;"; break;
      case '<': escaped += "&lt;"; break;
      case '>': escaped += "&gt;"; break;
      case '"': escaped += "&quot;"; break;
      case '\'': escaped += "&apos;"; break;
      default: escaped += character;
    }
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

void write_attribute(std::ostream& out, const std::string& file_name, std::int64_t count, const HeavyData& data) {
  out << "        <Attribute Name=\"" << data.dataset << "\" AttributeType=\"" << (data.is_vector ? "Vector" : "Scalar")
      << "\" Center=\"Node\">\n";
  write_data_item(out, "          ", file_name, count, data);
  out << "        </Attribute>\n";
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

void write_gas_grid(std::ostream& out, const std::string& grid_name, const std::string& time_text,
                    const std::string& file_name, const XdmfSeries::GasGrid& gas) {
  const std::vector<std::int64_t>& cells = gas.cells;
  const std::vector<std::int64_t> nodes = {cells[0] + 1, cells[1] + 1, cells[2] + 1};
  const std::string cell_dimensions = reversed_triple(cells);
  out << "      <Grid Name=\"" << xml_escaped(grid_name) << "\" GridType=\"Uniform\">\n"
      << "        <Time Value=\"" << time_text << "\" />\n"
      << "        <Topology TopologyType=\"3DCoRectMesh\" Dimensions=\"" << reversed_triple(nodes) << "\" />\n"
      << "        <Geometry GeometryType=\"ORIGIN_DXDYDZ\">\n"
      << "          <DataItem Dimensions=\"3\" NumberType=\"Float\" Precision=\"8\" Format=\"XML\">"
      << reversed_triple(gas.origin) << "</DataItem>\n"
      << "          <DataItem Dimensions=\"3\" NumberType=\"Float\" Precision=\"8\" Format=\"XML\">"
      << reversed_triple(gas.spacing) << "</DataItem>\n"
      << "        </Geometry>\n";
  std::vector<std::pair<std::string, bool>> attributes = {{"void_fraction", false},
                                                          {"pressure", false},
                                                          {"density", false},
                                                          {"interstitial_velocity", true},
                                                          {"superficial_velocity", true}};
  for (const std::string& tracer : gas.tracers) attributes.emplace_back("tracer_" + tracer, false);
  for (const auto& [dataset, is_vector] : attributes) {
    out << "        <Attribute Name=\"" << dataset << "\" AttributeType=\"" << (is_vector ? "Vector" : "Scalar")
        << "\" Center=\"Cell\">\n"
        << "          <DataItem Dimensions=\"" << cell_dimensions << (is_vector ? " 3" : "")
        << "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << xml_escaped(file_name) << ":/gas/" << dataset
        << "</DataItem>\n"
        << "        </Attribute>\n";
  }
  out << "      </Grid>\n";
}

}  // namespace

XdmfSeries::XdmfSeries(std::filesystem::path index_path) : m_path(std::move(index_path)) {}

void XdmfSeries::add_snapshot(const std::filesystem::path& snapshot_path) {
  SnapshotEntry entry;
  {
    const File file = File::open_read_only(snapshot_path);
    const Group particles = file.root().open_group("particles");
    entry.time = read_double_attribute(particles, "time");
    entry.count = read_int64_attribute(particles, "count");
    entry.has_gas = file.root().has("gas");
    if (entry.has_gas) {
      const Group gas = file.root().open_group("gas");
      entry.gas = {read_int64_dataset(gas, "cells"), read_double_dataset(gas, "origin"),
                   read_double_dataset(gas, "spacing"), {}};
      if (gas.has("tracer_names")) entry.gas.tracers = read_string_array_dataset(gas, "tracer_names");
      FREEBOARD_CHECK(entry.gas.cells.size() == 3 && entry.gas.origin.size() == 3 && entry.gas.spacing.size() == 3,
                      IoError, "HDF5 " << gas.describe() << " does not describe a 3D grid (cells, origin, spacing)");
    }
  }
  const std::filesystem::path directory = m_path.parent_path().empty() ? "." : m_path.parent_path();
  std::error_code error;
  entry.file_name = std::filesystem::relative(snapshot_path, directory, error).generic_string();
  FREEBOARD_CHECK(!error && !entry.file_name.empty(), IoError,
                  "cannot express snapshot '" << snapshot_path.string() << "' relative to the XDMF index directory '"
                                              << directory.string() << "'");
  m_snapshots.push_back(entry);
  rewrite();
}

void XdmfSeries::rewrite() const {
  static constexpr HeavyData position = {"position", "Float", 8, true};
  static constexpr HeavyData connectivity = {"polyvertex_connectivity", "UInt", 4, false};
  static constexpr HeavyData attributes[] = {{"id", "UInt", 4, false},
                                             {"species", "UInt", 2, false},
                                             {"radius", "Float", 8, false},
                                             {"velocity", "Float", 8, true},
                                             {"angular_velocity", "Float", 8, true}};

  write_text_atomically(m_path, [&](std::ostream& out) {
    out << "<?xml version=\"1.0\" ?>\n"
        << "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
        << "<Xdmf Version=\"3.0\">\n"
        << "  <Domain>\n"
        << "    <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (const SnapshotEntry& entry : m_snapshots) {
      const std::string grid_name = std::filesystem::path(entry.file_name).stem().string();
      out << "      <Grid Name=\"" << xml_escaped(grid_name) << "\" GridType=\"Uniform\">\n"
          << "        <Time Value=\"" << exact_decimal(entry.time) << "\" />\n"
          << "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << entry.count
          << "\" NodesPerElement=\"1\">\n";
      write_data_item(out, "          ", entry.file_name, entry.count, connectivity);
      out << "        </Topology>\n"
          << "        <Geometry GeometryType=\"XYZ\">\n";
      write_data_item(out, "          ", entry.file_name, entry.count, position);
      out << "        </Geometry>\n";
      for (const HeavyData& attribute : attributes) {
        write_attribute(out, entry.file_name, entry.count, attribute);
      }
      out << "      </Grid>\n";
    }
    out << "    </Grid>\n";
    if (std::any_of(m_snapshots.begin(), m_snapshots.end(), [](const SnapshotEntry& entry) { return entry.has_gas; })) {
      out << "    <Grid Name=\"gas\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
      for (const SnapshotEntry& entry : m_snapshots) {
        if (!entry.has_gas) continue;
        const std::string grid_name = "gas_" + std::filesystem::path(entry.file_name).stem().string();
        write_gas_grid(out, grid_name, exact_decimal(entry.time), entry.file_name, entry.gas);
      }
      out << "    </Grid>\n";
    }
    out << "  </Domain>\n"
        << "</Xdmf>\n";
  });
}

}  // namespace freeboard::io
