// HDF5 datatypes of stored values: see hdf5_type.hpp.
#include "io/hdf5_type.hpp"

#include <algorithm>

#include "core/error.hpp"

namespace freeboard::io {

namespace {

std::string class_name(H5T_class_t type_class) {
  switch (type_class) {
    case H5T_INTEGER: return "integer";
    case H5T_FLOAT: return "floating point";
    case H5T_STRING: return "string";
    case H5T_COMPOUND: return "compound";
    default: return "class " + std::to_string(int(type_class));
  }
}

std::string type_name(hid_t type) {
  const H5T_class_t type_class = H5Tget_class(type);
  std::string name = std::to_string(H5Tget_size(type)) + "-byte ";
  if (type_class == H5T_INTEGER) {
    name += H5Tget_sign(type) == H5T_SGN_NONE ? "unsigned " : "signed ";
  }
  return name + class_name(type_class);
}

}  // namespace

Handle fixed_string_type(std::size_t length, const std::string& where) {
  Handle type(checked_id(H5Tcopy(H5T_C_S1), "create a string type for", where), H5Tclose);
  check_hdf5(H5Tset_size(type.get(), std::max<std::size_t>(length, 1)), "size the string type of", where);
  check_hdf5(H5Tset_strpad(type.get(), H5T_STR_NULLPAD), "set the string padding of", where);
  check_hdf5(H5Tset_cset(type.get(), H5T_CSET_UTF8), "set the character set of", where);
  return type;
}

void check_stored_type(hid_t stored, hid_t expected, const std::string& where) {
  const bool same_class = H5Tget_class(stored) == H5Tget_class(expected);
  const bool same_size = H5Tget_size(stored) == H5Tget_size(expected);
  const bool same_sign = H5Tget_class(expected) != H5T_INTEGER || H5Tget_sign(stored) == H5Tget_sign(expected);
  FREEBOARD_CHECK(same_class && same_size && same_sign, IoError,
                  "HDF5 " << where << " holds " << type_name(stored) << " values, expected " << type_name(expected));
}

std::size_t check_fixed_string_type(hid_t stored, const std::string& where) {
  FREEBOARD_CHECK(H5Tget_class(stored) == H5T_STRING && H5Tis_variable_str(stored) == 0, IoError,
                  "HDF5 " << where << " holds " << type_name(stored) << " values, expected a fixed-length string");
  return H5Tget_size(stored);
}

std::string unpad(const char* field, std::size_t size) {
  std::size_t length = size;
  while (length > 0 && field[length - 1] == '\0') {
    --length;
  }
  return std::string(field, length);
}

}  // namespace freeboard::io
