// Writing and reading whole HDF5 datasets: numeric arrays, Vec3 arrays and strings.
//
// Every dataset Freeboard writes carries two string attributes, `unit` (SI, e.g. "m", "m/s", "rad/s";
// "1" for dimensionless numbers, counts, ids and text) and `location` (where the values live:
// "particle", "contact", "cell", "face_x", "global"), so that a reader never has to guess either.
// The `Annotation` argument of every writer makes forgetting them impossible.
//
// Numbers are stored in the machine's native type (H5T_NATIVE_*), so a double written and read back
// is the same bit pattern. A Vec3 array is an N x 3 dataset of doubles; a string is a scalar dataset
// of a fixed-length, null-padded UTF-8 string; a string array is a rank-1 dataset of such strings.
// Readers check the stored type class, size and signedness and the rank against what they are asked
// for and throw IoError (naming file and dataset) on any mismatch: no silent conversions.
//
// The one exception to native storage is the compact checkpoint (io/compact_checkpoint.hpp), which
// carries a run to another checkout in a file small enough to keep with the code: its writers store
// datasets chunked, byte-shuffled and deflated, and its particle kinematics as single-precision floats
// (each value rounded to the nearest float, a relative change of at most 2^-24 = 6e-8), read back
// into doubles by read_single_precision_vec3_dataset alone, so that no other reader converts silently.
//
// Deliberately not here: reading shaped datasets back (only Python's analysis/ reads them), partial
// (hyperslab) reads and writes; datasets are small enough (one value per particle or cell) to be
// written in one call.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/vec3.hpp"
#include "io/hdf5_file.hpp"

namespace freeboard::io {

// The two attributes every dataset carries.
struct Annotation {
  std::string unit;      // SI unit, "1" when dimensionless
  std::string location;  // "particle", "contact", "cell", "face_x", "global", ...
};

// Writes a rank-1 dataset `name` below `group` with the values and the annotation attributes.
void write_dataset(const Group& group, const std::string& name, std::span<const double> values,
                   const Annotation& annotation);
void write_dataset(const Group& group, const std::string& name, std::span<const std::int32_t> values,
                   const Annotation& annotation);
void write_dataset(const Group& group, const std::string& name, std::span<const std::uint32_t> values,
                   const Annotation& annotation);
void write_dataset(const Group& group, const std::string& name, std::span<const std::uint16_t> values,
                   const Annotation& annotation);
void write_dataset(const Group& group, const std::string& name, std::span<const std::int64_t> values,
                   const Annotation& annotation);
// Writes an N x 3 dataset of doubles, row k = values[k].
void write_dataset(const Group& group, const std::string& name, std::span<const Vec3> values,
                   const Annotation& annotation);
// Writes a dataset of doubles of rank 1 to 4 with the given shape, `values` in row-major order (last
// index fastest); gas fields use it as nz x ny x nx (x-fastest storage is exactly this order).
void write_shaped_dataset(const Group& group, const std::string& name, std::span<const double> values,
                          std::span<const std::size_t> shape, const Annotation& annotation);
// Writes a rank-1 dataset of strings.
void write_dataset(const Group& group, const std::string& name, std::span<const std::string> values,
                   const Annotation& annotation);
// Writes a scalar string dataset (used for texts too long for an attribute, such as the case file).
void write_string_dataset(const Group& group, const std::string& name, const std::string& text,
                          const Annotation& annotation);

// Compressed rank-1 datasets (chunked, shuffled, deflated), read back by the ordinary readers.
void write_compressed_dataset(const Group& group, const std::string& name, std::span<const double> values,
                              const Annotation& annotation);
void write_compressed_dataset(const Group& group, const std::string& name, std::span<const std::uint32_t> values,
                              const Annotation& annotation);
void write_compressed_dataset(const Group& group, const std::string& name, std::span<const std::uint16_t> values,
                              const Annotation& annotation);
// Writes an N x 3 dataset of single-precision floats (each value rounded to the nearest float), compressed.
void write_single_precision_dataset(const Group& group, const std::string& name, std::span<const Vec3> values,
                                    const Annotation& annotation);

// Copies object `name` below `source` (a dataset, or a group with everything below it) to the same name
// below `destination`, with every dataset compressed as above and every attribute kept; values keep
// their stored type, so they read back bit for bit.
void copy_compressed(const Group& source, const std::string& name, const Group& destination);

std::vector<double> read_double_dataset(const Group& group, const std::string& name);
// Reads a dataset written by write_shaped_dataset; throws IoError unless its shape is `shape`.
std::vector<double> read_shaped_dataset(const Group& group, const std::string& name,
                                        std::span<const std::size_t> shape);
std::vector<std::int32_t> read_int32_dataset(const Group& group, const std::string& name);
std::vector<std::uint32_t> read_uint32_dataset(const Group& group, const std::string& name);
std::vector<std::uint16_t> read_uint16_dataset(const Group& group, const std::string& name);
std::vector<std::int64_t> read_int64_dataset(const Group& group, const std::string& name);
std::vector<Vec3> read_vec3_dataset(const Group& group, const std::string& name);
// Reads an N x 3 dataset of single-precision floats (write_single_precision_dataset) into doubles.
std::vector<Vec3> read_single_precision_vec3_dataset(const Group& group, const std::string& name);
std::vector<std::string> read_string_array_dataset(const Group& group, const std::string& name);
std::string read_string_dataset(const Group& group, const std::string& name);

// Reads the `unit` and `location` attributes of dataset `name` below `group`.
Annotation read_annotation(const Group& group, const std::string& name);

}  // namespace freeboard::io
