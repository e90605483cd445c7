// Gas output: the checkpoint restores every gas field bit for bit, ghosts and time levels included;
// the snapshot's /gas group has the shapes, values and annotations its header promises; a gas frame's
// cell particle velocity reads back bit for bit, and a frame without it still reads; the XDMF index
// shows the gas grid beside the particles.
#include <catch2/catch.hpp>

#include <hdf5.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/gas_checkpoint.hpp"
#include "io/gas_fields.hpp"
#include "io/hdf5_dataset.hpp"
#include "io/particle_snapshot.hpp"
#include "io/provenance.hpp"
#include "io/tracer_checkpoint.hpp"
#include "io/tracer_fields.hpp"
#include "io/xdmf_series.hpp"
#include "io_test_support.hpp"

using namespace freeboard;
using freeboard::testing::awkward;
using freeboard::testing::same_bits;
using freeboard::testing::TemporaryDirectory;

namespace {

const io::RunProvenance test_provenance = testing::provenance_for_tests("", 1);

const StaggeredGrid grid = StaggeredGrid::box({3, 4, 2}, {{0.3, 0.8, 0.1}}, {{0.0, -0.1, 0.0}});

// Every value of every field distinct and awkward (NaN, -0.0, denormals, ...).
flow::FlowState awkward_state() {
  flow::FlowState state(grid, 0.0, 0.0);
  std::size_t k = 0;
  auto fill = [&](std::vector<double>& values) {
    for (double& value : values) value = awkward(k++);
  };
  for (CellField* field : {&state.pressure, &state.density, &state.void_fraction, &state.void_density,
                           &state.previous_void_density, &state.before_previous_void_density})
    fill(field->values);
  for (FaceVector* vector :
       {&state.velocity, &state.mass_flux, &state.previous_velocity, &state.before_previous_velocity})
    for (const Axis axis : all_axes) fill((*vector)[axis].values);
  state.time = 0.30000000000000004;
  state.n_steps = 1234567;
  return state;
}

// A shaped dataset of doubles: its dimensions and values.
struct ShapedData {
  std::vector<hsize_t> shape;
  std::vector<double> values;
};

ShapedData read_shaped(const io::File& file, const std::string& path) {
  const hid_t dataset = H5Dopen2(file.root().id(), path.c_str(), H5P_DEFAULT);
  REQUIRE(dataset >= 0);
  const hid_t space = H5Dget_space(dataset);
  ShapedData data;
  data.shape.resize(std::size_t(H5Sget_simple_extent_ndims(space)));
  H5Sget_simple_extent_dims(space, data.shape.data(), nullptr);
  data.values.resize(std::size_t(H5Sget_simple_extent_npoints(space)));
  H5Dread(dataset, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.values.data());
  H5Sclose(space);
  H5Dclose(dataset);
  return data;
}

}  // namespace

TEST_CASE("a gas checkpoint restores every field bit for bit, ghosts and time levels included", "[unit][io]") {
  const TemporaryDirectory directory("gas_checkpoint");
  const auto path = directory / "checkpoint.h5";
  const flow::FlowState written = awkward_state();
  io::write_hdf5_atomically(path, [&](const io::File& file) {
    io::write_gas_checkpoint(file.root().create_group("checkpoint"), written);
  });
  const io::File file = io::File::open_read_only(path);
  const flow::FlowState read = io::read_gas_checkpoint(file.root().open_group("checkpoint"), grid);
  CHECK(same_bits(std::vector<double>{read.time}, std::vector<double>{written.time}));
  CHECK(read.n_steps == written.n_steps);
  for (auto member : {&flow::FlowState::pressure, &flow::FlowState::density, &flow::FlowState::void_fraction,
                      &flow::FlowState::void_density, &flow::FlowState::previous_void_density,
                      &flow::FlowState::before_previous_void_density})
    CHECK(same_bits((read.*member).values, (written.*member).values));
  for (auto member : {&flow::FlowState::velocity, &flow::FlowState::mass_flux, &flow::FlowState::previous_velocity,
                      &flow::FlowState::before_previous_velocity})
    for (const Axis axis : all_axes) CHECK(same_bits((read.*member)[axis].values, (written.*member)[axis].values));
  const freeboard::testing::DatasetAnnotationCheck check = freeboard::testing::check_dataset_annotations(file);
  CHECK(check.n_datasets == 6 + 4 * 3);
  CHECK(check.missing.empty());

  // The same file read onto another grid is refused, naming the dataset.
  const StaggeredGrid other = StaggeredGrid::box({3, 5, 2}, {{0.3, 0.8, 0.1}});
  CHECK_THROWS_AS(io::read_gas_checkpoint(file.root().open_group("checkpoint"), other), IoError);
}

TEST_CASE("a snapshot's gas fields have their shapes, values, units and locations", "[unit][io]") {
  const TemporaryDirectory directory("gas_fields");
  flow::FlowState state(grid, 101325.0, 1.2);
  // Known fields: eps = 0.4 + 0.1 i, u_x = face index i, u_y = 2, u_z = 0, p = 1000 j.
  for (int k = -1; k <= 2; ++k)
    for (int j = -1; j <= 4; ++j)
      for (int i = -1; i <= 3; ++i) {
        state.void_fraction({i, j, k}) = 0.4 + 0.1 * i;
        state.pressure({i, j, k}) = 1000.0 * j;
      }
  for_each_interior(state.velocity[Axis::x].layout,
                    [&](const Index3& face) { state.velocity[Axis::x](face) = face[0]; });
  for_each_interior(state.velocity[Axis::y].layout, [&](const Index3& face) { state.velocity[Axis::y](face) = 2.0; });
  state.time = 0.25;
  const auto path = directory / io::particle_snapshot_file_name(0);
  io::write_particle_snapshot(path, freeboard::testing::ordinary_particles(5), 0.25, 10, test_provenance,
                              [&](const io::File& file) { io::write_gas_fields(file, grid, state); });

  const io::File file = io::File::open_read_only(path);
  const ShapedData void_fraction = read_shaped(file, "/gas/void_fraction");
  CHECK(void_fraction.shape == std::vector<hsize_t>{2, 4, 3});
  // x fastest: value (k=1, j=2, i=1) is at (1 * 4 + 2) * 3 + 1.
  CHECK(void_fraction.values[(1 * 4 + 2) * 3 + 1] == Approx(0.5).epsilon(1e-15));
  CHECK(read_shaped(file, "/gas/pressure").values[(0 * 4 + 3) * 3 + 2] == 3000.0);
  CHECK(read_shaped(file, "/gas/velocity_x").shape == std::vector<hsize_t>{2, 4, 4});
  CHECK(read_shaped(file, "/gas/velocity_y").shape == std::vector<hsize_t>{2, 5, 3});
  CHECK(read_shaped(file, "/gas/velocity_z").shape == std::vector<hsize_t>{3, 4, 3});
  const ShapedData interstitial = read_shaped(file, "/gas/interstitial_velocity");
  const ShapedData superficial = read_shaped(file, "/gas/superficial_velocity");
  CHECK(interstitial.shape == std::vector<hsize_t>{2, 4, 3, 3});
  // Cell (i=1, j=0, k=0): u_x = (1 + 2) / 2; U_x = (eps_f u)_avg with eps_f 0.45 and 0.55 on faces 1 and 2.
  const std::size_t cell = 3 * ((0 * 4 + 0) * 3 + 1);
  CHECK(interstitial.values[cell + 0] == Approx(1.5));
  CHECK(interstitial.values[cell + 1] == Approx(2.0));
  CHECK(superficial.values[cell + 0] == Approx(0.5 * (0.45 * 1.0 + 0.55 * 2.0)));
  CHECK(superficial.values[cell + 1] == Approx(0.5 * 2.0));
  CHECK(superficial.values[cell + 2] == 0.0);
  const freeboard::testing::DatasetAnnotationCheck check = freeboard::testing::check_dataset_annotations(file);
  CHECK(check.missing.empty());
  CHECK(io::read_annotation(file.root().open_group("gas"), "velocity_y").location == "face_y");
  CHECK(io::read_annotation(file.root().open_group("gas"), "pressure").unit == "Pa");

  io::XdmfSeries series(directory / "particles.xmf");
  series.add_snapshot(path);
  const std::string text = freeboard::testing::read_text(series.path());
  CHECK(text.find("<Grid Name=\"particles_000000\" GridType=\"Collection\" CollectionType=\"Spatial\">") !=
        std::string::npos);
  CHECK(text.find("<Grid Name=\"gas\" GridType=\"Uniform\">") != std::string::npos);
  CHECK(text.find("TopologyType=\"3DCoRectMesh\" Dimensions=\"3 5 4\"") != std::string::npos);
  CHECK(text.find(">0 -0.1 0</DataItem>") != std::string::npos);  // origin z y x
  CHECK(text.find(">particles_000000.h5:/gas/superficial_velocity<") != std::string::npos);
  CHECK(text.find("Dimensions=\"2 4 3 3\"") != std::string::npos);
}

TEST_CASE("a gas frame's particle velocity reads back bit for bit, and an older frame without it still reads",
          "[unit][io]") {
  const TemporaryDirectory directory("gas_frame_particle_velocity");
  flow::FlowState state(grid, 101325.0, 1.2);
  state.time = 0.125;
  // Every value distinct and awkward: NaN (the fill of cells without particles), -0.0, denormals, ...
  std::vector<double> written(3 * std::size_t(grid.n_cells_total()));
  for (std::size_t k = 0; k < written.size(); ++k) written[k] = k % 5 == 0 ? std::nan("") : awkward(k);
  const auto with_field = directory / io::gas_frame_file_name(0),
             without_field = directory / io::gas_frame_file_name(1);
  io::write_hdf5_atomically(with_field, [&](const io::File& file) {
    io::write_run_provenance(file, test_provenance);
    io::write_gas_fields(file, grid, state);
    io::write_particle_velocity(file, grid, written);
  });
  io::write_hdf5_atomically(without_field, [&](const io::File& file) {
    io::write_run_provenance(file, test_provenance);
    io::write_gas_fields(file, grid, state);
  });
  {
    const io::File file = io::File::open_read_only(with_field);
    CHECK(read_shaped(file, "/gas/particle_velocity").shape == std::vector<hsize_t>{2, 4, 3, 3});
    const io::Annotation annotation = io::read_annotation(file.root().open_group("gas"), "particle_velocity");
    CHECK(annotation.unit == "m/s");
    CHECK(annotation.location == "cell");
    CHECK(freeboard::testing::check_dataset_annotations(file).missing.empty());
    const io::SnapshotGas gas = io::read_gas_fields(file);
    CHECK(same_bits(gas.particle_velocity, written));
    CHECK(gas.state.time == 0.125);
  }
  {
    const io::File file = io::File::open_read_only(without_field);
    const io::SnapshotGas gas = io::read_gas_fields(file);
    CHECK(gas.particle_velocity.empty());
    CHECK(gas.state.time == 0.125);
  }
  // A field that does not fit the grid is refused before anything is written.
  written.pop_back();
  CHECK_THROWS_AS(io::write_hdf5_atomically(directory / "short.h5",
                                            [&](const io::File& file) {
                                              io::write_gas_fields(file, grid, state);
                                              io::write_particle_velocity(file, grid, written);
                                            }),
                  IoError);
}

TEST_CASE("tracer fields sit in /gas beside the gas fields and in the XDMF gas grid", "[unit][io]") {
  const TemporaryDirectory directory("tracer_fields");
  flow::FlowState state(grid, 101325.0, 1.2);
  scalar::TracerTransport tracers(grid, {false, false, false}, scalar::TracerSettings{}, {"jet", "pulse_2"},
                                  {1e-5, 2e-5});
  CellField jet(grid, 0.0), pulse(grid, 0.0);
  jet({2, 3, 1}) = 0.75;
  pulse({0, 1, 0}) = 0.5;
  tracers.initialise(state.void_density, {jet, pulse});
  const auto path = directory / io::particle_snapshot_file_name(0);
  io::write_particle_snapshot(path, freeboard::testing::ordinary_particles(2), 0.0, 0, test_provenance,
                              [&](const io::File& file) {
                                io::write_gas_fields(file, grid, state);
                                io::write_tracer_fields(file, tracers);
                              });
  {
    const io::File file = io::File::open_read_only(path);
    const ShapedData field = read_shaped(file, "/gas/tracer_jet");
    CHECK(field.shape == std::vector<hsize_t>{2, 4, 3});
    CHECK(field.values[(1 * 4 + 3) * 3 + 2] == 0.75);
    CHECK(read_shaped(file, "/gas/tracer_pulse_2").values[(0 * 4 + 1) * 3 + 0] == 0.5);
    CHECK(freeboard::testing::check_dataset_annotations(file).missing.empty());
  }
  io::XdmfSeries series(directory / "particles.xmf");
  series.add_snapshot(path);
  const std::string text = freeboard::testing::read_text(series.path());
  CHECK(text.find("<Attribute Name=\"tracer_jet\" AttributeType=\"Scalar\" Center=\"Cell\">") != std::string::npos);
  CHECK(text.find(">particles_000000.h5:/gas/tracer_pulse_2<") != std::string::npos);
}

TEST_CASE("a tracer checkpoint round-trips bit for bit and belongs to its tracers", "[unit][io]") {
  const TemporaryDirectory directory("tracer_checkpoint");
  const auto path = directory / "checkpoint.h5";
  scalar::TracerCheckpoint written;
  std::size_t k = 0;
  for (int n = 0; n < 24; ++n) written.carrier_density.push_back(awkward(k++));
  written.mass_fraction = {std::vector<double>(24), std::vector<double>(24)};
  for (auto& field : written.mass_fraction)
    for (double& value : field) value = awkward(k++);
  written.injected = {awkward(k++), awkward(k++)};
  written.outflow = {awkward(k++), awkward(k++)};
  written.time = 0.30000000000000004;
  written.n_steps = 77;
  const std::vector<std::string> names = {"jet", "pulse_2"};
  io::write_hdf5_atomically(path, [&](const io::File& file) {
    io::write_tracer_checkpoint(file.root().create_group("checkpoint"), names, written);
  });
  const io::File file = io::File::open_read_only(path);
  const scalar::TracerCheckpoint read = io::read_tracer_checkpoint(file.root().open_group("checkpoint"), names);
  CHECK(same_bits(read.carrier_density, written.carrier_density));
  CHECK(same_bits(read.mass_fraction[0], written.mass_fraction[0]));
  CHECK(same_bits(read.mass_fraction[1], written.mass_fraction[1]));
  CHECK(same_bits(read.injected, written.injected));
  CHECK(same_bits(read.outflow, written.outflow));
  CHECK(same_bits(std::vector<double>{read.time}, std::vector<double>{written.time}));
  CHECK(read.n_steps == 77);
  CHECK_THROWS_AS(io::read_tracer_checkpoint(file.root().open_group("checkpoint"), {"jet"}), IoError);
}
