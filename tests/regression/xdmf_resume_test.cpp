// The XDMF indexes of a run stopped, cut off (as by a kill during an append) and resumed: particles.xmf
// and gas.xmf end up with the bytes of the indexes written whole from the run's files.
#include <omp.h>

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "casefile/case_config.hpp"
#include "io/gas_fields.hpp"
#include "io/particle_snapshot.hpp"
#include "io/xdmf_series.hpp"
#include "run/case_run.hpp"
#include "support/quiet_run.hpp"
#include "support/slab_case.hpp"

using namespace freeboard;

namespace {

std::string text_of(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The index of `count` numbered files written whole, in a scratch file beside the run's.
std::string whole_index(const std::filesystem::path& directory, io::XdmfSeries::Content content, int count) {
  std::vector<std::filesystem::path> files;
  for (int k = 0; k < count; ++k)
    files.push_back(directory / (content == io::XdmfSeries::Content::snapshots ? io::particle_snapshot_file_name(k)
                                                                               : io::gas_frame_file_name(k)));
  const auto path = directory / "whole.xmf";
  io::XdmfSeries(path, content).rebuild(files);
  const std::string text = text_of(path);
  std::filesystem::remove(path);
  return text;
}

}  // namespace

TEST_CASE("a resumed run's XDMF indexes are those written whole, a cut-off entry repaired", "[regression][io]") {
  omp_set_num_threads(1);
  const auto directory = std::filesystem::temp_directory_path() / "freeboard_xdmf_resume_test";
  std::filesystem::remove_all(directory);
  const std::string text =
      testing::slab_case_text({"0.004", 400, "0.02"}) +
      "[output]\nsnapshot_interval = 0.001\ncheckpoint_interval = 1.0\ngas_frame_interval = 0.001\n";
  const casefile::CaseConfig config = casefile::read_case_text(text, "slab.toml");
  run::RunOptions options = testing::quiet_run_options(directory, 25);
  REQUIRE(run::run_case(config, options) == 0);
  // Stopped at 2.5 ms: snapshots and frames at 0, 1 and 2 ms. Cut both indexes inside their last entry.
  for (const char* name : {"particles.xmf", "gas.xmf"}) {
    const auto path = directory / name;
    std::filesystem::resize_file(path, std::filesystem::file_size(path) - 600);
  }
  options.resume = true;
  options.max_steps = 0;
  REQUIRE(run::run_case(config, options) == 0);
  CHECK(text_of(directory / "particles.xmf") == whole_index(directory, io::XdmfSeries::Content::snapshots, 5));
  CHECK(text_of(directory / "gas.xmf") == whole_index(directory, io::XdmfSeries::Content::gas_frames, 5));
}
