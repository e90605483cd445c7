// Atomic replacement of output files: see atomic_file.hpp.
#include "io/atomic_file.hpp"

#include <fstream>
#include <system_error>

#include "core/error.hpp"

namespace freeboard::io {

namespace {

void remove_quietly(const std::filesystem::path& path) {
  std::error_code ignored;
  std::filesystem::remove(path, ignored);
}

void rename_onto(const std::filesystem::path& temporary, const std::filesystem::path& path) {
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  FREEBOARD_CHECK(!error, IoError,
                  "cannot rename '" << temporary.string() << "' onto '" << path.string() << "': " << error.message());
}

// Runs `write_temporary`, then renames; on any exception removes the temporary file and rethrows.
void replace_atomically(const std::filesystem::path& path, const std::function<void()>& write_temporary) {
  const std::filesystem::path temporary = temporary_path(path);
  try {
    write_temporary();
    rename_onto(temporary, path);
  } catch (...) {
    remove_quietly(temporary);
    throw;
  }
}

}  // namespace

std::filesystem::path temporary_path(const std::filesystem::path& path) {
  std::filesystem::path temporary = path;
  temporary += ".tmp";
  return temporary;
}

void write_hdf5_atomically(const std::filesystem::path& path, const std::function<void(const File&)>& write) {
  replace_atomically(path, [&] {
    File file = File::create(temporary_path(path));
    write(file);
    file.close();
  });
}

void write_text_atomically(const std::filesystem::path& path, const std::function<void(std::ostream& out)>& write) {
  replace_atomically(path, [&] {
    const std::filesystem::path temporary = temporary_path(path);
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    FREEBOARD_CHECK(out.is_open(), IoError, "cannot create text file '" << temporary.string() << "'");
    write(out);
    out.close();
    FREEBOARD_CHECK(!out.fail(), IoError, "cannot write text file '" << temporary.string() << "'");
  });
}

}  // namespace freeboard::io
