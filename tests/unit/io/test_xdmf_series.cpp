// XDMF index: names every snapshot file with its time, points into the right datasets, and is
// well-formed XML.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/particle_snapshot.hpp"
#include "io/xdmf_series.hpp"
#include "io_test_support.hpp"

using namespace freeboard;
using freeboard::testing::TemporaryDirectory;

namespace {

const io::RunProvenance test_provenance = testing::provenance_for_tests("", 1);

std::size_t occurrences(const std::string& text, const std::string& pattern) {
  std::size_t count = 0;
  for (std::size_t at = text.find(pattern); at != std::string::npos; at = text.find(pattern, at + 1)) {
    ++count;
  }
  return count;
}

// True when every start tag is closed by the matching end tag in order (self-closing tags count as
// both); the XML declaration and the DOCTYPE are skipped. Enough to catch a forgotten </Grid>.
bool has_matching_tags(const std::string& text) {
  std::vector<std::string> open;
  for (std::size_t at = text.find('<'); at != std::string::npos; at = text.find('<', at + 1)) {
    const std::size_t end = text.find('>', at);
    if (end == std::string::npos) {
      return false;
    }
    const std::string tag = text.substr(at + 1, end - at - 1);
    if (tag.empty() || tag[0] == '?' || tag[0] == '!') {
      continue;
    }
    const bool is_end_tag = tag[0] == '/';
    const bool is_self_closing = tag.back() == '/';
    const std::string name = tag.substr(is_end_tag ? 1 : 0, tag.find_first_of(" /", 1) - (is_end_tag ? 1 : 0));
    if (is_end_tag) {
      if (open.empty() || open.back() != name) {
        return false;
      }
      open.pop_back();
    } else if (!is_self_closing) {
      open.push_back(name);
    }
  }
  return open.empty();
}

}  // namespace

TEST_CASE("the tag checker of this test rejects unbalanced XML", "[unit][io]") {
  CHECK(has_matching_tags("<?xml version=\"1.0\" ?><a><b x=\"1\" /><c>text</c></a>"));
  CHECK_FALSE(has_matching_tags("<a><b></a></b>"));
  CHECK_FALSE(has_matching_tags("<a><b></b>"));
}

TEST_CASE("the XDMF index lists every snapshot with its file name and time", "[unit][io]") {
  const TemporaryDirectory directory("xdmf_series");
  const std::vector<double> times = {0.0, 0.05, 0.30000000000000004};
  const std::vector<std::size_t> counts = {4, 4, 7};
  io::XdmfSeries series(directory / "particles.xmf");
  for (std::size_t k = 0; k < times.size(); ++k) {
    const auto snapshot = directory / io::particle_snapshot_file_name(std::int64_t(k));
    io::write_particle_snapshot(snapshot, freeboard::testing::ordinary_particles(counts[k]), times[k],
                                std::int64_t(100 * k), test_provenance);
    series.add_snapshot(snapshot);
  }
  CHECK(series.n_snapshots() == 3);
  REQUIRE(std::filesystem::exists(series.path()));
  CHECK_FALSE(std::filesystem::exists(io::temporary_path(series.path())));

  const std::string text = freeboard::testing::read_text(series.path());
  CHECK(has_matching_tags(text));
  CHECK(text.find("<Xdmf Version=\"3.0\"") != std::string::npos);
  CHECK(text.find("CollectionType=\"Temporal\"") != std::string::npos);
  CHECK(occurrences(text, "<Grid ") == 4);  // the collection and one grid per snapshot
  CHECK(occurrences(text, "TopologyType=\"Polyvertex\"") == 3);
  // Exact shortest decimals, so a reader sees the very times of the files.
  CHECK(text.find("<Time Value=\"0\"") != std::string::npos);
  CHECK(text.find("<Time Value=\"0.05\"") != std::string::npos);
  CHECK(text.find("<Time Value=\"0.30000000000000004\"") != std::string::npos);
  for (std::size_t k = 0; k < times.size(); ++k) {
    const std::string file_name = io::particle_snapshot_file_name(std::int64_t(k));
    // Relative names without a directory: the output folder can be moved as a whole.
    CHECK(text.find(">" + file_name + ":/particles/position<") != std::string::npos);
    for (const char* dataset : {"id", "species", "radius", "velocity", "angular_velocity", "polyvertex_connectivity"}) {
      CHECK(text.find(file_name + ":/particles/" + dataset + "<") != std::string::npos);
    }
  }
  CHECK(occurrences(text, "Dimensions=\"7 3\"") == 3);  // position, velocity, angular_velocity of the last
  CHECK(occurrences(text, "AttributeType=\"Vector\"") == 6);
  CHECK(occurrences(text, "AttributeType=\"Scalar\"") == 9);
}

TEST_CASE("the XDMF index names snapshots in another folder relative to itself", "[unit][io]") {
  const TemporaryDirectory directory("xdmf_relative");
  std::filesystem::create_directories(directory / "snapshots");
  const auto snapshot = directory / "snapshots" / io::particle_snapshot_file_name(3);
  io::write_particle_snapshot(snapshot, freeboard::testing::ordinary_particles(2), 1.5, 3, test_provenance);
  io::XdmfSeries series(directory / "particles.xmf");
  series.add_snapshot(snapshot);
  const std::string text = freeboard::testing::read_text(series.path());
  CHECK(text.find(">snapshots/particles_000003.h5:/particles/position<") != std::string::npos);
  CHECK(text.find("<Time Value=\"1.5\"") != std::string::npos);
}

TEST_CASE("adding a snapshot that does not exist is an IoError and keeps the index", "[unit][io]") {
  const TemporaryDirectory directory("xdmf_missing_snapshot");
  io::XdmfSeries series(directory / "particles.xmf");
  CHECK_THROWS_AS(series.add_snapshot(directory / "particles_000009.h5"), IoError);
  CHECK(series.n_snapshots() == 0);
  CHECK_FALSE(std::filesystem::exists(series.path()));
}
