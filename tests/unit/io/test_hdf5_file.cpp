// The RAII HDF5 layer: every supported dataset and attribute type round-trips exactly, and every
// failure is an IoError naming the file and the object.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "core/error.hpp"
#include "io/hdf5_attribute.hpp"
#include "io/hdf5_dataset.hpp"
#include "io/hdf5_file.hpp"
#include "io_test_support.hpp"

using namespace freeboard;
using freeboard::testing::TemporaryDirectory;

namespace {

const io::Annotation test_annotation{.unit = "m", .location = "global"};

}  // namespace

TEST_CASE("every dataset type round-trips unchanged", "[unit][io]") {
  const TemporaryDirectory directory("hdf5_datasets");
  const auto path = directory / "datasets.h5";
  const std::vector<double> doubles = freeboard::testing::awkward_doubles();
  const std::vector<std::int32_t> int32s = {0, -1, 2147483647, -2147483647 - 1};
  const std::vector<std::uint32_t> uint32s = {0, 1, 4294967295u, 0xFFFFFF00u};
  const std::vector<std::uint16_t> uint16s = {0, 1, 65535};
  const std::vector<std::int64_t> int64s = {0, -1, 9223372036854775807LL, -9223372036854775807LL - 1};
  const std::vector<Vec3> vec3s = {{{1.0, -0.0, 1e-300}}, {{0.1, 0.2, 0.3}}};
  const std::vector<std::string> strings = {"outputs_written", "", "ünïcödé", "a longer name than the others"};
  const std::string long_text(100000, 'x');  // beyond HDF5's 64 KiB attribute limit
  {
    io::File file = io::File::create(path);
    const io::Group group = file.root().create_group("data");
    io::write_dataset(group, "doubles", doubles, test_annotation);
    io::write_dataset(group, "int32s", int32s, test_annotation);
    io::write_dataset(group, "uint32s", uint32s, test_annotation);
    io::write_dataset(group, "uint16s", uint16s, test_annotation);
    io::write_dataset(group, "int64s", int64s, test_annotation);
    io::write_dataset(group, "vec3s", vec3s, test_annotation);
    io::write_dataset(group, "strings", strings, test_annotation);
    io::write_dataset(group, "empty_doubles", std::vector<double>{}, test_annotation);
    io::write_dataset(group, "empty_vec3s", std::vector<Vec3>{}, test_annotation);
    io::write_dataset(group, "empty_strings", std::vector<std::string>{}, test_annotation);
    io::write_string_dataset(group, "long_text", long_text, test_annotation);
    io::write_string_dataset(group, "empty_text", "", test_annotation);
  }
  const io::File file = io::File::open_read_only(path);
  const io::Group group = file.root().open_group("data");
  CHECK(freeboard::testing::same_bits(io::read_double_dataset(group, "doubles"), doubles));
  CHECK(io::read_int32_dataset(group, "int32s") == int32s);
  CHECK(io::read_uint32_dataset(group, "uint32s") == uint32s);
  CHECK(io::read_uint16_dataset(group, "uint16s") == uint16s);
  CHECK(io::read_int64_dataset(group, "int64s") == int64s);
  CHECK(freeboard::testing::same_bits(io::read_vec3_dataset(group, "vec3s"), vec3s));
  CHECK(io::read_string_array_dataset(group, "strings") == strings);
  CHECK(io::read_double_dataset(group, "empty_doubles").empty());
  CHECK(io::read_vec3_dataset(group, "empty_vec3s").empty());
  CHECK(io::read_string_array_dataset(group, "empty_strings").empty());
  CHECK(io::read_string_dataset(group, "long_text") == long_text);
  CHECK(io::read_string_dataset(group, "empty_text").empty());
  const io::Annotation annotation = io::read_annotation(group, "vec3s");
  CHECK(annotation.unit == "m");
  CHECK(annotation.location == "global");
}

TEST_CASE("every attribute type round-trips unchanged", "[unit][io]") {
  const TemporaryDirectory directory("hdf5_attributes");
  const auto path = directory / "attributes.h5";
  {
    const io::File file = io::File::create(path);
    const io::Group group = file.root().create_group("values");
    io::write_double_attribute(group, "subnormal", std::numeric_limits<double>::denorm_min());
    io::write_double_attribute(group, "negative_zero", -0.0);
    io::write_int64_attribute(group, "big", -9223372036854775807LL - 1);
    io::write_string_attribute(group, "text", "m/s^2");
    io::write_string_attribute(group, "empty", "");
  }
  const io::File file = io::File::open_read_only(path);
  const io::Group group = file.root().open_group("values");
  CHECK(io::read_double_attribute(group, "subnormal") == std::numeric_limits<double>::denorm_min());
  CHECK(std::signbit(io::read_double_attribute(group, "negative_zero")));
  CHECK(io::read_int64_attribute(group, "big") == -9223372036854775807LL - 1);
  CHECK(io::read_string_attribute(group, "text") == "m/s^2");
  CHECK(io::read_string_attribute(group, "empty").empty());
  CHECK(io::has_attribute(group.id(), group.describe(), "text"));
  CHECK_FALSE(io::has_attribute(group.id(), group.describe(), "absent"));
}

TEST_CASE("a missing file is an IoError naming the path", "[unit][io]") {
  const TemporaryDirectory directory("hdf5_missing_file");
  const auto path = directory / "absent.h5";
  CHECK_THROWS_AS(io::File::open_read_only(path), IoError);
  CHECK_THROWS_WITH(io::File::open_read_only(path), Catch::Contains(path.string()));
  // A file that exists but is not HDF5 fails inside HDF5; the message still names it.
  const auto not_hdf5 = directory / "not_hdf5.h5";
  std::ofstream(not_hdf5) << "plain text";
  CHECK_THROWS_WITH(io::File::open_read_only(not_hdf5), Catch::Contains(not_hdf5.string()));
  CHECK_THROWS_WITH(io::File::create(directory / "no_such_folder" / "x.h5"), Catch::Contains("no_such_folder"));
}

TEST_CASE("reading a dataset as the wrong type or shape is an IoError naming the object", "[unit][io]") {
  const TemporaryDirectory directory("hdf5_wrong_type");
  const auto path = directory / "typed.h5";
  {
    const io::File file = io::File::create(path);
    const io::Group group = file.root().create_group("particles");
    io::write_dataset(group, "species", std::vector<std::uint16_t>{1, 2}, test_annotation);
    io::write_dataset(group, "radius", std::vector<double>{1.0, 2.0}, test_annotation);
    io::write_double_attribute(group, "time", 1.0);
  }
  const io::File file = io::File::open_read_only(path);
  const io::Group group = file.root().open_group("particles");
  CHECK_THROWS_AS(io::read_int32_dataset(group, "species"), IoError);
  CHECK_THROWS_WITH(io::read_uint32_dataset(group, "species"),
                    Catch::Contains("/particles/species") && Catch::Contains(path.string()));
  CHECK_THROWS_WITH(io::read_int64_dataset(group, "radius"), Catch::Contains("floating point"));
  CHECK_THROWS_WITH(io::read_vec3_dataset(group, "radius"), Catch::Contains("rank 1, expected 2"));
  CHECK_THROWS_WITH(io::read_double_dataset(group, "mass"),
                    Catch::Contains("/particles/mass") && Catch::Contains("does not exist"));
  CHECK_THROWS_WITH(io::read_int64_attribute(group, "time"), Catch::Contains("attribute 'time'"));
  CHECK_THROWS_WITH(io::read_string_attribute(group, "step"), Catch::Contains("does not exist"));
  CHECK_THROWS_WITH(file.root().open_group("checkpoint"), Catch::Contains("/checkpoint"));
}

TEST_CASE("a file cannot be closed while one of its groups is still open", "[unit][io]") {
  // The semi close degree turns a forgotten open object into an error instead of a file that stays
  // open after close(), which would let the atomic rename publish an incomplete file.
  const TemporaryDirectory directory("hdf5_close_degree");
  io::File file = io::File::create(directory / "open_group.h5");
  const io::Group group = file.root().create_group("still_open");
  CHECK_THROWS_WITH(file.close(), Catch::Contains("still open"));
}
