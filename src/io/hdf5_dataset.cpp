// Writing and reading whole HDF5 datasets: see hdf5_dataset.hpp.
#include "io/hdf5_dataset.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <string_view>
#include <type_traits>

#include "core/digest.hpp"
#include "core/error.hpp"
#include "io/hdf5_attribute.hpp"
#include "io/hdf5_type.hpp"

namespace freeboard::io {

namespace {

// An N x 3 dataset is read and written straight from the Vec3 array, which must be three packed doubles.
static_assert(sizeof(Vec3) == 3 * sizeof(double));

// The attribute with the FNV-1a 64 digest of a scalar string dataset's stored bytes, in 16 hex digits.
constexpr const char* string_digest_name = "fnv1a_64";

std::string digest_text(std::string_view bytes) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(fnv1a_64(bytes)));
  return text;
}

void write_annotation(hid_t dataset, const std::string& where, const Annotation& annotation) {
  write_string_attribute(dataset, where, "unit", annotation.unit);
  write_string_attribute(dataset, where, "location", annotation.location);
}

// How a dataset is stored: plain, or byte-shuffled and deflated (compact checkpoints). Either way in
// chunks, each with a Fletcher-32 checksum that HDF5 verifies on every read: a flipped bit in a
// checkpoint or snapshot is an error naming the file and the dataset, never a silently changed
// state. (The shape, type and attributes live in the object headers, which carry checksums of their
// own in the file format File::create asks for.)
enum class Layout { contiguous, compressed };

// Bytes per chunk: 1 MiB (2^16 rows of a particle's three doubles at most) keeps the deflate window
// busy and a damaged chunk small without holding a whole particle array twice.
constexpr hsize_t bytes_per_chunk = 1 << 20;

// Chunked storage with a Fletcher-32 checksum (after the compression, so that it checks the stored bytes).
void set_checksummed_chunks(hid_t properties, int rank, const std::array<hsize_t, 4>& dims, std::size_t value_size,
                            Layout layout, const std::string& where) {
  std::array<hsize_t, 4> chunk = dims;
  hsize_t row_bytes = value_size;
  for (int d = 1; d < rank; ++d) row_bytes *= dims[d];
  chunk[0] = std::clamp<hsize_t>(bytes_per_chunk / std::max<hsize_t>(row_bytes, 1), 1, dims[0]);
  check_hdf5(H5Pset_chunk(properties, rank, chunk.data()), "set the chunks of", where);
  if (layout == Layout::compressed) {
    check_hdf5(H5Pset_shuffle(properties), "set the byte shuffle of", where);
    check_hdf5(H5Pset_deflate(properties, 6), "set the deflate filter of", where);
  }
  check_hdf5(H5Pset_fletcher32(properties), "set the checksum of", where);
}

// Creates dataset `name` of the given shape (rank 0 = scalar) in file type `file_type` and fills it from
// `data` in memory type `type` (HDF5 converts, e.g. double to float); returns the open dataset.
Handle create_array(const Group& group, const std::string& name, hid_t type, const void* data, int rank,
                    std::array<hsize_t, 4> dims, Layout layout, hid_t file_type = H5I_INVALID_HID) {
  const std::string where = group.describe(name);
  const Handle properties(checked_id(H5Pcreate(H5P_DATASET_CREATE), "create dataset properties for", where), H5Pclose);
  check_hdf5(H5Pset_obj_track_times(properties.get(), false), "disable time tracking for", where);
  // An empty selection needs no buffer, and an empty std::vector may not have one.
  const bool is_empty = rank > 0 && std::find(dims.begin(), dims.begin() + rank, hsize_t(0)) != dims.begin() + rank;
  const hid_t stored_type = file_type == H5I_INVALID_HID ? type : file_type;
  if (rank > 0 && !is_empty)
    set_checksummed_chunks(properties.get(), rank, dims, H5Tget_size(stored_type), layout, where);
  const Handle space(checked_id(rank == 0 ? H5Screate(H5S_SCALAR) : H5Screate_simple(rank, dims.data(), nullptr),
                                "create the dataspace of", where),
                     H5Sclose);
  Handle dataset(checked_id(H5Dcreate2(group.id(), name.c_str(), stored_type, space.get(), H5P_DEFAULT,
                                       properties.get(), H5P_DEFAULT),
                            "create dataset", where),
                 H5Dclose);
  if (!is_empty) {
    check_hdf5(H5Dwrite(dataset.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "write dataset", where);
  }
  return dataset;
}

void write_array(const Group& group, const std::string& name, hid_t type, const void* data, int rank,
                 std::array<hsize_t, 4> dims, const Annotation& annotation, Layout layout = Layout::contiguous,
                 hid_t file_type = H5I_INVALID_HID) {
  const Handle dataset = create_array(group, name, type, data, rank, dims, layout, file_type);
  write_annotation(dataset.get(), group.describe(name), annotation);
}

// Copies every attribute of `from` to `to` as raw bytes of its own type (Freeboard's are numbers and
// fixed-length strings). A C callback of H5Aiterate2: it reports failure by a negative return.
herr_t copy_attribute(hid_t from, const char* name, const H5A_info_t*, void* to) {
  const Handle attribute(H5Aopen(from, name, H5P_DEFAULT), H5Aclose);
  if (!attribute.is_open()) return -1;
  const Handle type(H5Aget_type(attribute.get()), H5Tclose);
  const Handle space(H5Aget_space(attribute.get()), H5Sclose);
  const hssize_t n_values = H5Sget_simple_extent_npoints(space.get());
  if (!type.is_open() || !space.is_open() || n_values < 0) return -1;
  std::vector<unsigned char> bytes(std::max<std::size_t>(std::size_t(n_values), 1) * H5Tget_size(type.get()));
  const Handle copy(H5Acreate2(*static_cast<hid_t*>(to), name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
                    H5Aclose);
  if (!copy.is_open() || H5Aread(attribute.get(), type.get(), bytes.data()) < 0 ||
      H5Awrite(copy.get(), type.get(), bytes.data()) < 0)
    return -1;
  return 0;
}

void copy_attributes(hid_t from, hid_t to, const std::string& where) {
  check_hdf5(H5Aiterate2(from, H5_INDEX_NAME, H5_ITER_INC, nullptr, copy_attribute, &to), "copy the attributes of",
             where);
}

// The names of the links directly below a group, in name order.
herr_t collect_name(hid_t, const char* name, const H5L_info_t*, void* names) {
  static_cast<std::vector<std::string>*>(names)->push_back(name);
  return 0;
}

void write_rows(const Group& group, const std::string& name, hid_t type, const void* data, std::size_t n_rows,
                const Annotation& annotation, Layout layout = Layout::contiguous) {
  write_array(group, name, type, data, 1, {hsize_t(n_rows), 0, 0, 0}, annotation, layout);
}

struct OpenDataset {
  Handle dataset;
  Handle type;
  std::size_t n_rows = 0;
};

// Opens dataset `name` and checks its rank (and, for rank 2, its column count); the caller checks the type.
OpenDataset open_dataset(const Group& group, const std::string& name, int rank, hsize_t n_columns) {
  const std::string where = group.describe(name);
  FREEBOARD_CHECK(group.has(name), IoError, "HDF5 dataset " << where << " does not exist");
  OpenDataset opened;
  opened.dataset = Handle(checked_id(H5Dopen2(group.id(), name.c_str(), H5P_DEFAULT), "open dataset", where), H5Dclose);
  opened.type = Handle(checked_id(H5Dget_type(opened.dataset.get()), "get the type of", where), H5Tclose);
  const Handle space(checked_id(H5Dget_space(opened.dataset.get()), "get the dataspace of", where), H5Sclose);
  const int stored_rank = H5Sget_simple_extent_ndims(space.get());
  FREEBOARD_CHECK(stored_rank == rank, IoError,
                  "HDF5 dataset " << where << " has rank " << stored_rank << ", expected " << rank);
  std::array<hsize_t, 2> dims = {1, 1};
  if (rank > 0) {
    check_hdf5(H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr), "get the shape of", where);
  }
  FREEBOARD_CHECK(rank < 2 || dims[1] == n_columns, IoError,
                  "HDF5 dataset " << where << " has " << dims[1] << " columns, expected " << n_columns);
  opened.n_rows = std::size_t(dims[0]);
  return opened;
}

void read_all(const OpenDataset& opened, hid_t type, void* data, const std::string& where) {
  if (opened.n_rows > 0) {
    check_hdf5(H5Dread(opened.dataset.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "read dataset", where);
  }
}

// Reads a rank-1 array of native numbers (rank 2 with three columns when Value is Vec3).
template <typename Value>
std::vector<Value> read_rows(const Group& group, const std::string& name, hid_t type) {
  constexpr bool is_vec3 = std::is_same_v<Value, Vec3>;
  const OpenDataset opened = open_dataset(group, name, is_vec3 ? 2 : 1, 3);
  check_stored_type(opened.type.get(), type, "dataset " + group.describe(name));
  std::vector<Value> values(opened.n_rows);
  read_all(opened, type, values.data(), group.describe(name));
  return values;
}

}  // namespace

void write_dataset(const Group& group, const std::string& name, std::span<const double> values,
                   const Annotation& annotation) {
  write_rows(group, name, H5T_NATIVE_DOUBLE, values.data(), values.size(), annotation);
}

void write_dataset(const Group& group, const std::string& name, std::span<const std::int32_t> values,
                   const Annotation& annotation) {
  write_rows(group, name, H5T_NATIVE_INT32, values.data(), values.size(), annotation);
}

void write_dataset(const Group& group, const std::string& name, std::span<const std::uint32_t> values,
                   const Annotation& annotation) {
  write_rows(group, name, H5T_NATIVE_UINT32, values.data(), values.size(), annotation);
}

void write_dataset(const Group& group, const std::string& name, std::span<const std::uint16_t> values,
                   const Annotation& annotation) {
  write_rows(group, name, H5T_NATIVE_UINT16, values.data(), values.size(), annotation);
}

void write_dataset(const Group& group, const std::string& name, std::span<const std::int64_t> values,
                   const Annotation& annotation) {
  write_rows(group, name, H5T_NATIVE_INT64, values.data(), values.size(), annotation);
}

void write_dataset(const Group& group, const std::string& name, std::span<const Vec3> values,
                   const Annotation& annotation) {
  write_array(group, name, H5T_NATIVE_DOUBLE, values.data(), 2, {hsize_t(values.size()), 3, 0, 0}, annotation);
}

void write_compressed_dataset(const Group& group, const std::string& name, std::span<const double> values,
                              const Annotation& annotation) {
  write_rows(group, name, H5T_NATIVE_DOUBLE, values.data(), values.size(), annotation, Layout::compressed);
}

void write_compressed_dataset(const Group& group, const std::string& name, std::span<const std::uint32_t> values,
                              const Annotation& annotation) {
  write_rows(group, name, H5T_NATIVE_UINT32, values.data(), values.size(), annotation, Layout::compressed);
}

void write_compressed_dataset(const Group& group, const std::string& name, std::span<const std::uint16_t> values,
                              const Annotation& annotation) {
  write_rows(group, name, H5T_NATIVE_UINT16, values.data(), values.size(), annotation, Layout::compressed);
}

void write_single_precision_dataset(const Group& group, const std::string& name, std::span<const Vec3> values,
                                    const Annotation& annotation) {
  write_array(group, name, H5T_NATIVE_DOUBLE, values.data(), 2, {hsize_t(values.size()), 3, 0, 0}, annotation,
              Layout::compressed, H5T_NATIVE_FLOAT);
}

void copy_compressed(const Group& source, const std::string& name, const Group& destination) {
  const std::string where = source.describe(name);
  FREEBOARD_CHECK(source.has(name), IoError, "HDF5 object " << where << " does not exist");
  const Handle object(checked_id(H5Oopen(source.id(), name.c_str(), H5P_DEFAULT), "open", where), H5Oclose);
  if (H5Iget_type(object.get()) == H5I_GROUP) {
    const Group from = source.open_group(name);
    const Group to = destination.create_group(name);
    copy_attributes(from.id(), to.id(), where);
    std::vector<std::string> names;
    check_hdf5(H5Literate(from.id(), H5_INDEX_NAME, H5_ITER_INC, nullptr, collect_name, &names), "list", where);
    for (const std::string& child : names) copy_compressed(from, child, to);
    return;
  }
  const Handle type(checked_id(H5Dget_type(object.get()), "get the type of", where), H5Tclose);
  const Handle space(checked_id(H5Dget_space(object.get()), "get the dataspace of", where), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space.get());
  FREEBOARD_CHECK(rank >= 0 && rank <= 4, IoError,
                  "HDF5 dataset " << where << " has rank " << rank << ", expected 0 to 4");
  std::array<hsize_t, 4> dims = {0, 0, 0, 0};
  if (rank > 0) check_hdf5(H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr), "get the shape of", where);
  const hssize_t n_values = H5Sget_simple_extent_npoints(space.get());
  std::vector<unsigned char> bytes(std::max<std::size_t>(std::size_t(std::max<hssize_t>(n_values, 0)), 1) *
                                   H5Tget_size(type.get()));
  if (n_values > 0)
    check_hdf5(H5Dread(object.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data()), "read dataset", where);
  const Handle copy = create_array(destination, name, type.get(), bytes.data(), rank, dims, Layout::compressed);
  copy_attributes(object.get(), copy.get(), where);
}

void write_shaped_dataset(const Group& group, const std::string& name, std::span<const double> values,
                          std::span<const std::size_t> shape, const Annotation& annotation) {
  FREEBOARD_ASSERT(shape.size() >= 1 && shape.size() <= 4);
  std::array<hsize_t, 4> dims = {0, 0, 0, 0};
  std::size_t n_values = 1;
  for (std::size_t d = 0; d < shape.size(); ++d) {
    dims[d] = hsize_t(shape[d]);
    n_values *= shape[d];
  }
  FREEBOARD_ASSERT(n_values == values.size());
  write_array(group, name, H5T_NATIVE_DOUBLE, values.data(), int(shape.size()), dims, annotation);
}

void write_dataset(const Group& group, const std::string& name, std::span<const std::string> values,
                   const Annotation& annotation) {
  std::size_t field_size = 1;
  for (const std::string& value : values) {
    field_size = std::max(field_size, value.size());
  }
  // One null-padded field per string, back to back, as HDF5 stores fixed-length string arrays.
  std::vector<char> fields(values.size() * field_size, '\0');
  for (std::size_t k = 0; k < values.size(); ++k) {
    std::memcpy(fields.data() + k * field_size, values[k].data(), values[k].size());
  }
  const Handle type = fixed_string_type(field_size, group.describe(name));
  write_rows(group, name, type.get(), fields.data(), values.size(), annotation);
}

void write_string_dataset(const Group& group, const std::string& name, const std::string& text,
                          const Annotation& annotation) {
  const Handle type = fixed_string_type(text.size(), group.describe(name));
  const std::string padded = text.empty() ? std::string(1, '\0') : text;
  const Handle dataset = create_array(group, name, type.get(), padded.data(), 0, {0, 0, 0, 0}, Layout::contiguous);
  write_annotation(dataset.get(), group.describe(name), annotation);
  // A scalar cannot be chunked, so it carries its digest (checked by read_string_dataset) instead.
  write_string_attribute(dataset.get(), group.describe(name), string_digest_name, digest_text(padded));
}

std::vector<double> read_double_dataset(const Group& group, const std::string& name) {
  return read_rows<double>(group, name, H5T_NATIVE_DOUBLE);
}

std::vector<double> read_shaped_dataset(const Group& group, const std::string& name,
                                        std::span<const std::size_t> shape) {
  const std::string where = group.describe(name);
  FREEBOARD_CHECK(group.has(name), IoError, "HDF5 dataset " << where << " does not exist");
  const Handle dataset(checked_id(H5Dopen2(group.id(), name.c_str(), H5P_DEFAULT), "open dataset", where), H5Dclose);
  const Handle type(checked_id(H5Dget_type(dataset.get()), "get the type of", where), H5Tclose);
  check_stored_type(type.get(), H5T_NATIVE_DOUBLE, "dataset " + where);
  const Handle space(checked_id(H5Dget_space(dataset.get()), "get the dataspace of", where), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space.get());
  std::array<hsize_t, 4> dims = {0, 0, 0, 0};
  bool matches = rank == int(shape.size()) && rank >= 1 && rank <= 4;
  if (matches) check_hdf5(H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr), "get the shape of", where);
  std::size_t n_values = 1;
  for (std::size_t d = 0; matches && d < shape.size(); ++d) {
    matches = dims[d] == hsize_t(shape[d]);
    n_values *= shape[d];
  }
  std::ostringstream expected;
  for (std::size_t d = 0; d < shape.size(); ++d) expected << (d ? " x " : "") << shape[d];
  FREEBOARD_CHECK(matches, IoError, "HDF5 dataset " << where << " does not have the shape " << expected.str());
  std::vector<double> values(n_values);
  if (n_values > 0)
    check_hdf5(H5Dread(dataset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), "read dataset",
               where);
  return values;
}

std::vector<Vec3> read_single_precision_vec3_dataset(const Group& group, const std::string& name) {
  const OpenDataset opened = open_dataset(group, name, 2, 3);
  check_stored_type(opened.type.get(), H5T_NATIVE_FLOAT, "dataset " + group.describe(name));
  std::vector<Vec3> values(opened.n_rows);
  read_all(opened, H5T_NATIVE_DOUBLE, values.data(), group.describe(name));
  return values;
}

std::vector<std::int32_t> read_int32_dataset(const Group& group, const std::string& name) {
  return read_rows<std::int32_t>(group, name, H5T_NATIVE_INT32);
}

std::vector<std::uint32_t> read_uint32_dataset(const Group& group, const std::string& name) {
  return read_rows<std::uint32_t>(group, name, H5T_NATIVE_UINT32);
}

std::vector<std::uint16_t> read_uint16_dataset(const Group& group, const std::string& name) {
  return read_rows<std::uint16_t>(group, name, H5T_NATIVE_UINT16);
}

std::vector<std::int64_t> read_int64_dataset(const Group& group, const std::string& name) {
  return read_rows<std::int64_t>(group, name, H5T_NATIVE_INT64);
}

std::vector<Vec3> read_vec3_dataset(const Group& group, const std::string& name) {
  return read_rows<Vec3>(group, name, H5T_NATIVE_DOUBLE);
}

std::vector<std::string> read_string_array_dataset(const Group& group, const std::string& name) {
  const std::string where = group.describe(name);
  const OpenDataset opened = open_dataset(group, name, 1, 0);
  const std::size_t field_size = check_fixed_string_type(opened.type.get(), "dataset " + where);
  std::vector<char> fields(opened.n_rows * field_size, '\0');
  read_all(opened, opened.type.get(), fields.data(), where);
  std::vector<std::string> values;
  values.reserve(opened.n_rows);
  for (std::size_t k = 0; k < opened.n_rows; ++k) {
    values.push_back(unpad(fields.data() + k * field_size, field_size));
  }
  return values;
}

std::string read_string_dataset(const Group& group, const std::string& name) {
  const std::string where = group.describe(name);
  const OpenDataset opened = open_dataset(group, name, 0, 0);
  const std::size_t size = check_fixed_string_type(opened.type.get(), "dataset " + where);
  std::string buffer(size, '\0');
  check_hdf5(H5Dread(opened.dataset.get(), opened.type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer.data()),
             "read dataset", where);
  if (has_attribute(opened.dataset.get(), where, string_digest_name))
    FREEBOARD_CHECK(read_string_attribute(opened.dataset.get(), where, string_digest_name) == digest_text(buffer),
                    IoError, "HDF5 dataset " << where << " does not match its stored digest: the file is damaged");
  return unpad(buffer.data(), buffer.size());
}

Annotation read_annotation(const Group& group, const std::string& name) {
  const std::string where = group.describe(name);
  FREEBOARD_CHECK(group.has(name), IoError, "HDF5 dataset " << where << " does not exist");
  const Handle dataset(checked_id(H5Dopen2(group.id(), name.c_str(), H5P_DEFAULT), "open dataset", where), H5Dclose);
  return {read_string_attribute(dataset.get(), where, "unit"), read_string_attribute(dataset.get(), where, "location")};
}

}  // namespace freeboard::io
