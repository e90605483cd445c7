// Atomic files: a failed write leaves neither the final file nor the temporary, and an existing file
// is replaced only once the new one is complete.
#include <catch2/catch.hpp>

#include <filesystem>
#include <ostream>
#include <stdexcept>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/hdf5_attribute.hpp"
#include "io_test_support.hpp"

using namespace freeboard;
using freeboard::testing::TemporaryDirectory;

namespace {

void write_generation(const io::File& file, std::int64_t generation) {
  io::write_int64_attribute(file.root(), "generation", generation);
}

std::int64_t read_generation(const std::filesystem::path& path) {
  return io::read_int64_attribute(io::File::open_read_only(path).root(), "generation");
}

}  // namespace

TEST_CASE("the temporary file is the final path with .tmp appended, in the same directory", "[unit][io]") {
  CHECK(io::temporary_path("output/particles_000001.h5") == std::filesystem::path("output/particles_000001.h5.tmp"));
}

TEST_CASE("an HDF5 writer that throws leaves neither the final file nor the temporary", "[unit][io]") {
  const TemporaryDirectory directory("atomic_hdf5_throw");
  const auto path = directory / "snapshot.h5";
  bool temporary_existed = false;
  const auto failing_writer = [&](const io::File& file) {
    const io::Group group = file.root().create_group("particles");
    temporary_existed = std::filesystem::exists(io::temporary_path(path));
    throw std::runtime_error("simulated failure while writing");
  };
  CHECK_THROWS_WITH(io::write_hdf5_atomically(path, failing_writer), "simulated failure while writing");
  CHECK(temporary_existed);
  CHECK_FALSE(std::filesystem::exists(path));
  CHECK_FALSE(std::filesystem::exists(io::temporary_path(path)));
}

TEST_CASE("an existing HDF5 file is replaced only after a successful write", "[unit][io]") {
  const TemporaryDirectory directory("atomic_hdf5_replace");
  const auto path = directory / "checkpoint.h5";
  io::write_hdf5_atomically(path, [](const io::File& file) { write_generation(file, 1); });
  REQUIRE(read_generation(path) == 1);

  std::int64_t generation_seen_while_writing = 0;
  CHECK_THROWS(io::write_hdf5_atomically(path, [&](const io::File& file) {
    write_generation(file, 2);
    generation_seen_while_writing = read_generation(path);
    throw std::runtime_error("killed");
  }));
  CHECK(generation_seen_while_writing == 1);
  CHECK(read_generation(path) == 1);
  CHECK_FALSE(std::filesystem::exists(io::temporary_path(path)));

  io::write_hdf5_atomically(path, [&](const io::File& file) {
    write_generation(file, 3);
    generation_seen_while_writing = read_generation(path);
  });
  CHECK(generation_seen_while_writing == 1);
  CHECK(read_generation(path) == 3);
  CHECK_FALSE(std::filesystem::exists(io::temporary_path(path)));
}

TEST_CASE("a text writer that throws leaves the old text and no temporary", "[unit][io]") {
  const TemporaryDirectory directory("atomic_text");
  const auto path = directory / "particles.xmf";
  const auto failing_writer = [](std::ostream& out) {
    out << "partial";
    throw std::runtime_error("simulated failure");
  };
  CHECK_THROWS(io::write_text_atomically(path, failing_writer));
  CHECK_FALSE(std::filesystem::exists(path));
  CHECK_FALSE(std::filesystem::exists(io::temporary_path(path)));

  io::write_text_atomically(path, [](std::ostream& out) { out << "first"; });
  CHECK_THROWS(io::write_text_atomically(path, failing_writer));
  CHECK(freeboard::testing::read_text(path) == "first");
  CHECK_FALSE(std::filesystem::exists(io::temporary_path(path)));

  io::write_text_atomically(path, [](std::ostream& out) { out << "second"; });
  CHECK(freeboard::testing::read_text(path) == "second");
}

TEST_CASE("a text file in a missing directory is an IoError naming it", "[unit][io]") {
  const TemporaryDirectory directory("atomic_text_missing_directory");
  const auto path = directory / "absent" / "particles.xmf";
  CHECK_THROWS_AS(io::write_text_atomically(path, [](std::ostream& out) { out << "x"; }), IoError);
  CHECK_THROWS_WITH(io::write_text_atomically(path, [](std::ostream& out) { out << "x"; }), Catch::Contains("absent"));
}
