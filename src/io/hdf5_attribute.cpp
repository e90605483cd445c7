// Scalar HDF5 attributes: see hdf5_attribute.hpp.
#include "io/hdf5_attribute.hpp"

#include "core/error.hpp"
#include "io/hdf5_type.hpp"

namespace freeboard::io {

namespace {

std::string attribute_description(const std::string& where, const std::string& name) {
  return "attribute '" + name + "' of " + where;
}

void write_scalar(hid_t object, const std::string& where, const std::string& name, hid_t type, const void* value) {
  const std::string what = attribute_description(where, name);
  const Handle space(checked_id(H5Screate(H5S_SCALAR), "create the dataspace of", what), H5Sclose);
  const Handle attribute(checked_id(H5Acreate2(object, name.c_str(), type, space.get(), H5P_DEFAULT, H5P_DEFAULT),
                                    "create", what),
                         H5Aclose);
  check_hdf5(H5Awrite(attribute.get(), type, value), "write", what);
}

// Opens the attribute and checks that it holds exactly one value.
Handle open_scalar(hid_t object, const std::string& where, const std::string& name) {
  const std::string what = attribute_description(where, name);
  FREEBOARD_CHECK(has_attribute(object, where, name), IoError, "HDF5 " << what << " does not exist");
  Handle attribute(checked_id(H5Aopen(object, name.c_str(), H5P_DEFAULT), "open", what), H5Aclose);
  const Handle space(checked_id(H5Aget_space(attribute.get()), "get the dataspace of", what), H5Sclose);
  const hssize_t n_values = H5Sget_simple_extent_npoints(space.get());
  FREEBOARD_CHECK(n_values == 1, IoError, "HDF5 " << what << " holds " << n_values << " values, expected 1");
  return attribute;
}

void read_scalar(hid_t object, const std::string& where, const std::string& name, hid_t type, void* value) {
  const std::string what = attribute_description(where, name);
  const Handle attribute = open_scalar(object, where, name);
  const Handle stored(checked_id(H5Aget_type(attribute.get()), "get the type of", what), H5Tclose);
  check_stored_type(stored.get(), type, what);
  check_hdf5(H5Aread(attribute.get(), type, value), "read", what);
}

}  // namespace

void write_double_attribute(hid_t object, const std::string& where, const std::string& name, double value) {
  write_scalar(object, where, name, H5T_NATIVE_DOUBLE, &value);
}

void write_int64_attribute(hid_t object, const std::string& where, const std::string& name, std::int64_t value) {
  write_scalar(object, where, name, H5T_NATIVE_INT64, &value);
}

void write_string_attribute(hid_t object, const std::string& where, const std::string& name, const std::string& value) {
  const Handle type = fixed_string_type(value.size(), attribute_description(where, name));
  // The type is at least one byte long, so an empty value is written as one null byte.
  const std::string padded = value.empty() ? std::string(1, '\0') : value;
  write_scalar(object, where, name, type.get(), padded.data());
}

double read_double_attribute(hid_t object, const std::string& where, const std::string& name) {
  double value = 0.0;
  read_scalar(object, where, name, H5T_NATIVE_DOUBLE, &value);
  return value;
}

std::int64_t read_int64_attribute(hid_t object, const std::string& where, const std::string& name) {
  std::int64_t value = 0;
  read_scalar(object, where, name, H5T_NATIVE_INT64, &value);
  return value;
}

std::string read_string_attribute(hid_t object, const std::string& where, const std::string& name) {
  const std::string what = attribute_description(where, name);
  const Handle attribute = open_scalar(object, where, name);
  const Handle stored(checked_id(H5Aget_type(attribute.get()), "get the type of", what), H5Tclose);
  const std::size_t size = check_fixed_string_type(stored.get(), what);
  std::string buffer(size, '\0');
  check_hdf5(H5Aread(attribute.get(), stored.get(), buffer.data()), "read", what);
  return unpad(buffer.data(), buffer.size());
}

bool has_attribute(hid_t object, const std::string& where, const std::string& name) {
  const htri_t exists = H5Aexists(object, name.c_str());
  check_hdf5(exists < 0 ? -1 : 0, "look up", attribute_description(where, name));
  return exists > 0;
}

}  // namespace freeboard::io
