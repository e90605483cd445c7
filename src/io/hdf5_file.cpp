// HDF5 files and groups as RAII handles: see hdf5_file.hpp.
#include "io/hdf5_file.hpp"

#include <utility>

#include "core/error.hpp"

namespace freeboard::io {

namespace {

// HDF5 prints its whole error stack to stderr by default; Freeboard reports through IoError instead.
// Nor does it close the library at exit: after a failed write (a full disk, `ulimit -f`) the file
// stays half-closed in HDF5's tables, and closing it again at exit crashes; every file Freeboard writes
// is closed by its handle, and the operating system reclaims the rest.
void silence_hdf5_error_printing() {
  static const bool silenced = [] {
    H5dont_atexit();
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    return true;
  }();
  (void)silenced;
}

herr_t keep_innermost_description(unsigned position, const H5E_error2_t* error, void* client_data) {
  // The upward walk starts at the innermost call, which carries the root cause (errno, file name).
  if (position == 0 && error->desc != nullptr) {
    *static_cast<std::string*>(client_data) = error->desc;
  }
  return 0;
}

Handle file_access_properties(const std::filesystem::path& path) {
  Handle properties(checked_id(H5Pcreate(H5P_FILE_ACCESS), "create file access properties for", path.string()),
                    H5Pclose);
  check_hdf5(H5Pset_fclose_degree(properties.get(), H5F_CLOSE_SEMI), "set the close degree of", path.string());
  // The 1.8 file format: its superblock and object headers carry checksums (the 1.6 ones do not), so a
  // damaged header is an error on reading; any HDF5 since 1.8 and h5py read it.
  check_hdf5(H5Pset_libver_bounds(properties.get(), H5F_LIBVER_V18, H5F_LIBVER_V18), "set the file format of",
             path.string());
  return properties;
}

std::string file_description(const std::filesystem::path& path) { return "file '" + path.string() + "'"; }

}  // namespace

Handle::Handle(Handle&& other) noexcept
    : m_id(std::exchange(other.m_id, H5I_INVALID_HID)), m_closer(std::exchange(other.m_closer, nullptr)) {}

Handle& Handle::operator=(Handle&& other) noexcept {
  if (this != &other) {
    reset();
    m_id = std::exchange(other.m_id, H5I_INVALID_HID);
    m_closer = std::exchange(other.m_closer, nullptr);
  }
  return *this;
}

herr_t Handle::reset() noexcept {
  herr_t status = 0;
  if (m_id >= 0 && m_closer != nullptr) {
    status = m_closer(m_id);
  }
  m_id = H5I_INVALID_HID;
  m_closer = nullptr;
  return status;
}

std::string hdf5_error_detail() {
  std::string detail;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, keep_innermost_description, &detail);
  // A failed system call: "file write failed: time = ..., errno = 27, error message = 'File too large',
  // ..." becomes "file write failed: File too large".
  const std::string marker = "error message = '";
  if (const std::size_t start = detail.find(marker); start != std::string::npos) {
    const std::size_t end = detail.find('\'', start + marker.size());
    detail =
        detail.substr(0, detail.find(':')) + ": " + detail.substr(start + marker.size(), end - start - marker.size());
  }
  return detail;
}

void check_hdf5(herr_t status, const std::string& action, const std::string& where) {
  if (status < 0) {
    const std::string detail = hdf5_error_detail();
    throw IoError("HDF5 cannot " + action + " " + where + (detail.empty() ? "" : ": " + detail));
  }
}

hid_t checked_id(hid_t id, const std::string& action, const std::string& where) {
  check_hdf5(id < 0 ? -1 : 0, action, where);
  return id;
}

Group::Group(Handle handle, std::filesystem::path file_path, std::string object_path)
    : m_handle(std::move(handle)), m_file_path(std::move(file_path)), m_object_path(std::move(object_path)) {}

std::string Group::child_path(const std::string& name) const {
  return m_object_path == "/" ? "/" + name : m_object_path + "/" + name;
}

std::string Group::describe(const std::string& child_name) const {
  const std::string object = child_name.empty() ? m_object_path : child_path(child_name);
  return "'" + object + "' in " + file_description(m_file_path);
}

Group Group::create_group(const std::string& name) const {
  Handle properties(checked_id(H5Pcreate(H5P_GROUP_CREATE), "create group properties for", describe(name)), H5Pclose);
  check_hdf5(H5Pset_obj_track_times(properties.get(), false), "disable time tracking for", describe(name));
  Handle group(checked_id(H5Gcreate2(id(), name.c_str(), H5P_DEFAULT, properties.get(), H5P_DEFAULT), "create group",
                          describe(name)),
               H5Gclose);
  return Group(std::move(group), m_file_path, child_path(name));
}

Group Group::open_group(const std::string& name) const {
  FREEBOARD_CHECK(has(name), IoError, "HDF5 group " << describe(name) << " does not exist");
  Handle group(checked_id(H5Gopen2(id(), name.c_str(), H5P_DEFAULT), "open group", describe(name)), H5Gclose);
  return Group(std::move(group), m_file_path, child_path(name));
}

bool Group::has(const std::string& name) const {
  const htri_t exists = H5Lexists(id(), name.c_str(), H5P_DEFAULT);
  check_hdf5(exists < 0 ? -1 : 0, "look up", describe(name));
  return exists > 0;
}

void copy_object(const Group& source, const std::string& name, const Group& destination) {
  FREEBOARD_CHECK(source.has(name), IoError, "HDF5 object " << source.describe(name) << " does not exist");
  check_hdf5(H5Ocopy(source.id(), name.c_str(), destination.id(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT),
             "copy " + source.describe(name) + " to", destination.describe(name));
}

File::File(Handle file, std::filesystem::path path) : m_file(std::move(file)), m_path(std::move(path)) {
  Handle root(checked_id(H5Gopen2(m_file.get(), "/", H5P_DEFAULT), "open the root group of", file_description(m_path)),
              H5Gclose);
  m_root = Group(std::move(root), m_path, "/");
}

File File::create(const std::filesystem::path& path) {
  silence_hdf5_error_printing();
  const Handle access = file_access_properties(path);
  Handle creation(checked_id(H5Pcreate(H5P_FILE_CREATE), "create file creation properties for", file_description(path)),
                  H5Pclose);
  check_hdf5(H5Pset_obj_track_times(creation.get(), false), "disable time tracking for", file_description(path));
  Handle file(checked_id(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, creation.get(), access.get()), "create",
                         file_description(path)),
              H5Fclose);
  return File(std::move(file), path);
}

File File::open_read_only(const std::filesystem::path& path) {
  silence_hdf5_error_printing();
  FREEBOARD_CHECK(std::filesystem::exists(path), IoError, "HDF5 file '" << path.string() << "' does not exist");
  const Handle access = file_access_properties(path);
  Handle file(checked_id(H5Fopen(path.c_str(), H5F_ACC_RDONLY, access.get()), "open", file_description(path)),
              H5Fclose);
  return File(std::move(file), path);
}

File& File::operator=(File&& other) noexcept {
  if (this != &other) {
    m_root = std::move(other.m_root);
    m_file = std::move(other.m_file);
    m_path = std::move(other.m_path);
  }
  return *this;
}

void File::close() {
  m_root = Group();
  check_hdf5(m_file.reset(), "close", file_description(m_path));
}

}  // namespace freeboard::io
