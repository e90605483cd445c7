// HDF5 files and groups as RAII handles over the HDF5 C API.
//
// `Handle` owns one HDF5 identifier and closes it with the matching H5?close in its destructor; `Group`
// is an open group that knows its file and object path, so that every error can name both; `File` is
// an open file plus its root group. Any failing HDF5 call becomes a freeboard::IoError whose message
// names the file, the object path and HDF5's own innermost error description; HDF5's automatic
// printing of its error stack is switched off the first time a file is opened.
//
// Files are opened with the "semi" close degree (H5F_CLOSE_SEMI): closing a file while one of its
// groups or datasets is still open is an error instead of silently keeping the file open, so that
// `File::close` returning means the bytes are handed to the operating system. Object modification
// times are not recorded, so that two runs writing the same data write the same bytes apart from
// the explicit creation-time attribute of /run.
//
// Deliberately not here: datasets (io/hdf5_dataset.hpp), attributes (io/hdf5_attribute.hpp),
// atomic replacement of files (io/atomic_file.hpp). Serial HDF5 only, no parallel (MPI-IO) access, and
// not thread-safe: the serial HDF5 library must be called from one thread at a time.
// Reference: HDF5 1.10 C reference manual, https://docs.hdfgroup.org/hdf5/v1_10/
#pragma once

#include <hdf5.h>

#include <filesystem>
#include <string>

namespace freeboard::io {

// Owns one HDF5 identifier (file, group, dataset, dataspace, datatype, attribute or property list).
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);

  Handle() = default;
  Handle(hid_t id, Closer closer) : m_id(id), m_closer(closer) {}
  ~Handle() { reset(); }
  Handle(Handle&& other) noexcept;
  Handle& operator=(Handle&& other) noexcept;
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;

  hid_t get() const { return m_id; }
  bool is_open() const { return m_id >= 0; }
  // Closes now; returns the status of the H5?close call (negative on failure, 0 when nothing was open).
  herr_t reset() noexcept;

 private:
  hid_t m_id = H5I_INVALID_HID;
  Closer m_closer = nullptr;
};

// HDF5's own description of the innermost error of the current error stack ("" when there is none).
std::string hdf5_error_detail();

// Throws IoError "HDF5 cannot <action> <where>: <HDF5 detail>" when `status` is negative.
void check_hdf5(herr_t status, const std::string& action, const std::string& where);

// Returns `id` when valid; otherwise throws like check_hdf5.
hid_t checked_id(hid_t id, const std::string& action, const std::string& where);

// An open HDF5 group, the root group "/" included.
class Group {
 public:
  Group() = default;
  Group(Handle handle, std::filesystem::path file_path, std::string object_path);

  hid_t id() const { return m_handle.get(); }
  const std::filesystem::path& file_path() const { return m_file_path; }
  // Absolute object path inside the file, e.g. "/particles".
  const std::string& object_path() const { return m_object_path; }
  // Absolute object path of a child, e.g. child_path("radius") == "/particles/radius".
  std::string child_path(const std::string& name) const;
  // "'/particles/radius' in file 'out/particles_000001.h5'": the object named in error messages.
  std::string describe(const std::string& child_name = "") const;

  Group create_group(const std::string& name) const;
  Group open_group(const std::string& name) const;
  // True when a link `name` (group or dataset) exists directly below this group.
  bool has(const std::string& name) const;

 private:
  Handle m_handle;
  std::filesystem::path m_file_path;
  std::string m_object_path;
};

// Copies object `name` below `source` (a group with everything in it, or a dataset) to the same name
// below `destination`, which may be in another file; the copy keeps the stored types and layout.
void copy_object(const Group& source, const std::string& name, const Group& destination);

// An open HDF5 file and its root group.
class File {
 public:
  // Creates (truncating any existing file) for writing.
  static File create(const std::filesystem::path& path);
  static File open_read_only(const std::filesystem::path& path);

  File() = default;
  File(File&&) noexcept = default;
  File& operator=(File&& other) noexcept;
  ~File() = default;
  File(const File&) = delete;
  File& operator=(const File&) = delete;

  const Group& root() const { return m_root; }
  const std::filesystem::path& path() const { return m_path; }
  // Closes the root group and the file, throwing IoError when HDF5 reports a failure (for example a
  // group or dataset of this file that is still open). The destructor closes silently instead.
  void close();

 private:
  File(Handle file, std::filesystem::path path);

  // Declared before m_root so that the root group is closed first (destruction runs in reverse).
  Handle m_file;
  Group m_root;
  std::filesystem::path m_path;
};

}  // namespace freeboard::io
