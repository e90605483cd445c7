// The HDF5 datatypes of Freeboard's stored values and the check that a stored type is the expected one.
//
// Shared by the dataset and attribute functions. Strings are fixed-length, null-padded UTF-8 of at
// least one byte (HDF5 has no zero-length fixed strings); numbers use the native types. The check
// compares type class, size and, for integers, signedness, so that a uint16 species array is never
// read into an int32 or a double: reading a file written by another layout fails loudly instead of
// converting.
#pragma once

#include <cstddef>
#include <string>

#include "io/hdf5_file.hpp"

namespace freeboard::io {

// A fixed-length, null-padded UTF-8 string type holding `length` bytes (at least 1).
Handle fixed_string_type(std::size_t length, const std::string& where);

// Throws IoError when the stored type of `where` is not of the class, size and sign of `expected`
// (a native type such as H5T_NATIVE_DOUBLE).
void check_stored_type(hid_t stored, hid_t expected, const std::string& where);

// Throws IoError unless the stored type is a fixed-length string; returns its size in bytes.
std::size_t check_fixed_string_type(hid_t stored, const std::string& where);

// The text of one fixed-length string field with its trailing null padding removed.
std::string unpad(const char* field, std::size_t size);

}  // namespace freeboard::io
