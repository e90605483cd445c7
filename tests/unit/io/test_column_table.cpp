// ColumnTable: one description gives the CSV (header, integers as integers, times with 17 digits) and the
// HDF5 group (int64 and float64 datasets with unit and location); a ragged table is refused.
#include <catch2/catch.hpp>

#include <sstream>

#include "core/error.hpp"
#include "io/column_table.hpp"
#include "io/hdf5_dataset.hpp"
#include "io_test_support.hpp"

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
  CHECK(csv.str() == "track,time_s,centre_x_m,class\n3,0.10000000000000001,0.0123456789,P2\n"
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
