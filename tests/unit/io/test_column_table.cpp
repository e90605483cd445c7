// ColumnTable: one description gives the CSV (header, integers as integers, times with 17 digits) and the
// HDF5 group (int64 and float64 datasets with unit and location); a ragged table is refused; a CSV reads
// back with its numbers (times bit for bit) and texts, and a ragged CSV or a missing column is refused
// with the source named.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <sstream>

#include "core/error.hpp"
#include "io/column_table.hpp"
#include "io/hdf5_dataset.hpp"
#include "io_test_support.hpp"
#include "support/approx.hpp"

using namespace freeboard;

namespace {

io::ColumnTable two_rows() {
  return {{{"track", "1", io::ColumnKind::integer, {3.0, 12.0}, {}},
           {"time_s", "s", io::ColumnKind::time, {0.1, 0.30000000000000004}, {}},
           {"centre_x_m", "m", io::ColumnKind::real, {0.0123456789012, -2.5e-3}, {}}}};
}

}  // namespace

TEST_CASE("a column table is the same in CSV and in HDF5", "[unit][io]") {
  std::ostringstream csv;
  io::write_csv(csv, two_rows());
  CHECK(csv.str() == "track,time_s,centre_x_m\n3,0.10000000000000001,0.0123456789\n12,0.30000000000000004,-0.0025\n");

  testing::TemporaryDirectory directory("column_table");
  {
    io::File file = io::File::create(directory / "table.h5");
    io::write_table_group(file.root(), "cores", two_rows(), "vortex_core");
    file.close();
  }
  const io::File file = io::File::open_read_only(directory / "table.h5");
  const io::Group group = file.root().open_group("cores");
  CHECK(io::read_int64_dataset(group, "track") == std::vector<std::int64_t>{3, 12});
  // Doubles round-trip bit for bit.
  CHECK(io::read_double_dataset(group, "time_s") == std::vector<double>{0.1, 0.30000000000000004});
  CHECK(io::read_annotation(group, "centre_x_m").unit == "m");
  CHECK(io::read_annotation(group, "centre_x_m").location == "vortex_core");
}

TEST_CASE("a column table with columns of different lengths is refused", "[unit][io]") {
  io::ColumnTable ragged = two_rows();
  ragged.columns[1].values.pop_back();
  std::ostringstream csv;
  CHECK_THROWS_AS(io::write_csv(csv, ragged), Error);
}

TEST_CASE("a text column is written as it is to CSV and as strings to HDF5", "[unit][io]") {
  io::ColumnTable table = two_rows();
  table.columns.push_back({"class", "1", io::ColumnKind::text, {}, {"P2", "unclassified-intermediate"}});
  std::ostringstream csv;
  io::write_csv(csv, table);
  CHECK(csv.str() ==
        "track,time_s,centre_x_m,class\n3,0.10000000000000001,0.0123456789,P2\n"
        "12,0.30000000000000004,-0.0025,unclassified-intermediate\n");
  testing::TemporaryDirectory directory("column_table_text");
  {
    io::File file = io::File::create(directory / "table.h5");
    io::write_table_group(file.root(), "eruptions", table, "eruption");
    file.close();
  }
  const io::File file = io::File::open_read_only(directory / "table.h5");
  CHECK(io::read_string_array_dataset(file.root().open_group("eruptions"), "class") ==
        std::vector<std::string>{"P2", "unclassified-intermediate"});
  table.columns.back().texts.pop_back();
  CHECK_THROWS_AS(io::write_csv(csv, table), Error);
}

TEST_CASE("a CSV written from a column table reads back with its numbers and texts", "[unit][io]") {
  io::ColumnTable table = two_rows();
  table.columns.push_back({"alpha", "1", io::ColumnKind::real, {std::numeric_limits<double>::quiet_NaN(), 0.19}, {}});
  table.columns.push_back({"class", "1", io::ColumnKind::text, {}, {"P2", "no-release"}});
  std::ostringstream csv;
  io::write_csv(csv, table);
  std::istringstream in(csv.str());
  const io::ColumnTable read = io::read_csv(in, "table.csv");
  REQUIRE(read.columns.size() == 5);
  REQUIRE(read.n_rows() == 2);
  for (std::size_t c = 0; c < 5; ++c) CHECK(read.columns[c].name == table.columns[c].name);
  CHECK(read.columns[0].values == std::vector<double>{3.0, 12.0});
  // Times are written with 17 digits: bit for bit.
  CHECK(read.columns[1].values == std::vector<double>{0.1, 0.30000000000000004});
  // Reals are written with 9 significant digits.
  CHECK(read.columns[2].values[0] == freeboard::testing::approx(0.0123456789012, 0.0, 1e-9));
  CHECK(read.columns[2].values[1] == -2.5e-3);
  CHECK(std::isnan(read.columns[3].values[0]));
  CHECK(read.columns[3].kind == io::ColumnKind::real);
  CHECK(read.columns[4].kind == io::ColumnKind::text);
  CHECK(read.columns[4].texts == std::vector<std::string>{"P2", "no-release"});
  CHECK(&io::find_column(read, "class", "table.csv") == &read.columns[4]);
  CHECK_THROWS_WITH(io::find_column(read, "pair", "table.csv"),
                    Catch::Contains("table.csv") && Catch::Contains("'pair'"));

  std::istringstream ragged("track,time_s\n3,0.1\n4\n");
  CHECK_THROWS_WITH(io::read_csv(ragged, "ragged.csv"), Catch::Contains("ragged.csv, line 3"));
  std::istringstream header_only("track,time_s\n");
  CHECK(io::read_csv(header_only, "empty.csv").n_rows() == 0);
}
