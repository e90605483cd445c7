// Scalar HDF5 attributes: double, int64 and string.
//
// Attributes hold the small metadata of a group or dataset: the time [s] and step of a snapshot, the
// particle count, the provenance strings of /run, and the `unit` and `location` of every dataset.
// Strings are fixed-length, null-padded UTF-8, as in io/hdf5_dataset.hpp. The functions taking an
// `hid_t` work on any open object (group or dataset); `where` names it in error messages. Readers
// check the stored type and throw IoError on a mismatch instead of converting.
//
// Deliberately not here: array attributes (arrays are datasets, with units), and texts longer than
// HDF5's 64 KiB attribute limit (write those with write_string_dataset).
#pragma once

#include <cstdint>
#include <string>

#include "io/hdf5_file.hpp"

namespace freeboard::io {

void write_double_attribute(hid_t object, const std::string& where, const std::string& name, double value);
void write_int64_attribute(hid_t object, const std::string& where, const std::string& name, std::int64_t value);
void write_string_attribute(hid_t object, const std::string& where, const std::string& name, const std::string& value);

double read_double_attribute(hid_t object, const std::string& where, const std::string& name);
std::int64_t read_int64_attribute(hid_t object, const std::string& where, const std::string& name);
std::string read_string_attribute(hid_t object, const std::string& where, const std::string& name);

// The same on the group itself.
inline void write_double_attribute(const Group& group, const std::string& name, double value) {
  write_double_attribute(group.id(), group.describe(), name, value);
}
inline void write_int64_attribute(const Group& group, const std::string& name, std::int64_t value) {
  write_int64_attribute(group.id(), group.describe(), name, value);
}
inline void write_string_attribute(const Group& group, const std::string& name, const std::string& value) {
  write_string_attribute(group.id(), group.describe(), name, value);
}
inline double read_double_attribute(const Group& group, const std::string& name) {
  return read_double_attribute(group.id(), group.describe(), name);
}
inline std::int64_t read_int64_attribute(const Group& group, const std::string& name) {
  return read_int64_attribute(group.id(), group.describe(), name);
}
inline std::string read_string_attribute(const Group& group, const std::string& name) {
  return read_string_attribute(group.id(), group.describe(), name);
}

// True when the object has an attribute `name`.
bool has_attribute(hid_t object, const std::string& where, const std::string& name);

}  // namespace freeboard::io
