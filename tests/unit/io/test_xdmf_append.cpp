// The XDMF index grows by appending: an index built entry by entry has the bytes of the index written
// whole from the same files, a cut-off index is repaired by a rebuild, each append writes the same
// number of bytes however long the index, and gas frames get their own index with the cell fields.
#include <catch2/catch.hpp>

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "io/appended_text_file.hpp"
#include "io/atomic_file.hpp"
#include "io/gas_fields.hpp"
#include "io/particle_snapshot.hpp"
#include "io/xdmf_series.hpp"
#include "io_test_support.hpp"

using namespace freeboard;
using freeboard::testing::TemporaryDirectory;

namespace {

const io::RunProvenance test_provenance = testing::provenance_for_tests("", 1);

const StaggeredGrid grid = StaggeredGrid::box({3, 4, 2}, {{0.3, 0.8, 0.1}}, {{0.0, -0.1, 0.0}});

// Snapshots at 0, 0.01, 0.02, ... with /gas when `with_gas`.
std::vector<std::filesystem::path> write_snapshots(const std::filesystem::path& directory, int count, bool with_gas) {
  std::vector<std::filesystem::path> paths;
  for (int k = 0; k < count; ++k) {
    flow::FlowState state(grid, 101325.0, 1.2);
    state.time = 0.01 * k;
    const auto path = directory / io::particle_snapshot_file_name(k);
    std::function<void(const io::File&)> gas;
    if (with_gas) gas = [&](const io::File& file) { io::write_gas_fields(file, grid, state); };
    io::write_particle_snapshot(path, freeboard::testing::ordinary_particles(3 + k), state.time, 10 * k,
                                test_provenance, gas);
    paths.push_back(path);
  }
  return paths;
}

std::string appended_index(const std::filesystem::path& index_path, const std::vector<std::filesystem::path>& files,
                           io::XdmfSeries::Content content = io::XdmfSeries::Content::snapshots) {
  io::XdmfSeries series(index_path, content);
  for (const auto& file : files) series.add_snapshot(file);
  return freeboard::testing::read_text(index_path);
}

std::string rebuilt_index(const std::filesystem::path& index_path, const std::vector<std::filesystem::path>& files,
                          io::XdmfSeries::Content content = io::XdmfSeries::Content::snapshots) {
  io::XdmfSeries series(index_path, content);
  series.rebuild(files);
  return freeboard::testing::read_text(index_path);
}

}  // namespace

TEST_CASE("an XDMF index built by appends has the bytes of the index written whole", "[unit][io]") {
  const TemporaryDirectory directory("xdmf_append");
  for (const bool with_gas : {false, true}) {
    const auto files = write_snapshots(directory.path(), 4, with_gas);
    const std::string appended = appended_index(directory / "appended.xmf", files);
    CHECK(appended == rebuilt_index(directory / "whole.xmf", files));
    // After every append the file is a complete document.
    const std::string tail = "    </Grid>\n  </Domain>\n</Xdmf>\n";
    CHECK(appended.substr(appended.size() - tail.size()) == tail);
    if (with_gas) {
      // Each snapshot with /gas is one time step holding two blocks, particles and gas.
      CHECK(appended.find("<Grid Name=\"particles_000002\" GridType=\"Collection\" CollectionType=\"Spatial\">\n"
                          "        <Time Value=\"0.02\" />\n        <Grid Name=\"particles\" GridType=\"Uniform\">") !=
            std::string::npos);
      CHECK(appended.find("        <Grid Name=\"gas\" GridType=\"Uniform\">\n          <Topology "
                          "TopologyType=\"3DCoRectMesh\" Dimensions=\"3 5 4\" />") != std::string::npos);
    }
  }
}

TEST_CASE("an XDMF index cut off mid-entry is repaired by the rebuild of a resumed run", "[unit][io]") {
  const TemporaryDirectory directory("xdmf_repair");
  const auto files = write_snapshots(directory.path(), 3, true);
  const auto index_path = directory / "particles.xmf";
  const std::string whole = appended_index(index_path, files);
  std::filesystem::resize_file(index_path, whole.size() - 700);  // a kill during the last append
  // The resumed run's checkpoint came after the second snapshot: the index holds the first two, then
  // grows again by appending.
  io::XdmfSeries resumed(index_path);
  resumed.rebuild(std::vector<std::filesystem::path>(files.begin(), files.begin() + 2));
  resumed.add_snapshot(files[2]);
  CHECK(freeboard::testing::read_text(index_path) == whole);
  CHECK(resumed.n_snapshots() == 3);
  // An append to a file that changed under the index is refused rather than writing into its middle.
  std::filesystem::resize_file(index_path, whole.size() - 10);
  CHECK_THROWS_AS(resumed.add_snapshot(files[0]), IoError);
}

TEST_CASE("each append writes the entry and the closing tags only, whatever the length", "[unit][io]") {
  const TemporaryDirectory directory("appended_text");
  io::AppendedTextFile file(directory / "list.xml", "<list>\n", "</list>\n");
  const std::string entry = "  <entry value=\"0.123456789\" file=\"particles_000000.h5\" />\n";
  std::vector<double> seconds;
  for (int block = 0; block < 4; ++block) {
    const auto start = std::chrono::steady_clock::now();
    for (int k = 0; k < 500; ++k) {
      const std::uintmax_t before = file.bytes_written();
      file.append(entry);
      if (block + k > 0) REQUIRE(file.bytes_written() - before == entry.size() + 8);
    }
    seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  CHECK(std::filesystem::file_size(file.path()) == 7 + 2000 * entry.size() + 8);
  // The last 500 appends take about as long as the first 500 (a rewrite of the whole would be about
  // 7 times slower by then); the factor 4 leaves room for a busy machine.
  CHECK(seconds.back() < 4.0 * seconds.front() + 0.05);
  std::string expected = "<list>\n";
  for (int k = 0; k < 2000; ++k) expected += entry;
  CHECK(freeboard::testing::read_text(file.path()) == expected + "</list>\n");
}

TEST_CASE("gas frames have their own XDMF index with the cell fields of each frame", "[unit][io]") {
  const TemporaryDirectory directory("xdmf_gas_frames");
  std::vector<std::filesystem::path> frames;
  for (int k = 0; k < 3; ++k) {
    flow::FlowState state(grid, 101325.0, 1.2);
    state.time = 0.002 * k;
    frames.push_back(directory / io::gas_frame_file_name(k));
    io::write_hdf5_atomically(frames.back(), [&](const io::File& file) {
      io::write_run_provenance(file, test_provenance);
      io::write_gas_fields(file, grid, state);
      io::write_particle_velocity(file, grid, std::vector<double>(3 * std::size_t(grid.n_cells_total()), 0.0));
    });
  }
  const std::string text = appended_index(directory / "gas.xmf", frames, io::XdmfSeries::Content::gas_frames);
  CHECK(text == rebuilt_index(directory / "whole.xmf", frames, io::XdmfSeries::Content::gas_frames));
  CHECK(text.find("<Grid Name=\"gas\" GridType=\"Collection\" CollectionType=\"Temporal\">") != std::string::npos);
  CHECK(text.find("<Grid Name=\"gas_000002\" GridType=\"Uniform\">\n        <Time Value=\"0.004\" />") !=
        std::string::npos);
  CHECK(text.find(">gas_000001.h5:/gas/particle_velocity<") != std::string::npos);
  CHECK(text.find(">gas_000000.h5:/gas/void_fraction<") != std::string::npos);
  CHECK(text.find("/particles/") == std::string::npos);
  // A snapshot without /gas is no gas frame.
  const auto snapshot = write_snapshots(directory.path(), 1, false);
  io::XdmfSeries series(directory / "other.xmf", io::XdmfSeries::Content::gas_frames);
  CHECK_THROWS_AS(series.add_snapshot(snapshot[0]), IoError);
}
