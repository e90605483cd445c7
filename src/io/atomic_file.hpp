// Atomic replacement of output files: write `<path>.tmp`, close it, then rename it onto `<path>`.
//
// A run killed while writing (wall-time limit, crash, Ctrl-C) must never leave a half-written
// snapshot or checkpoint under the final name, and an older file under that name must stay intact
// until the new one is complete. The data go to a temporary file in the same directory (so the rename
// never crosses a file system and is atomic on POSIX), which is closed and checked before
// std::filesystem::rename replaces the final file in one step. If the writer throws, the temporary
// file is removed and the exception propagates; the final path is untouched.
//
// Deliberately not here: fsync. The rename protects against a killed process, not against losing
// power before the operating system has written its cache to disk.
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>

#include "io/hdf5_file.hpp"

namespace freeboard::io {

// The temporary sibling `<path>.tmp` that the atomic writers fill before renaming.
std::filesystem::path temporary_path(const std::filesystem::path& path);

// Creates `<path>.tmp` as an HDF5 file, lets `write` fill it, closes it and renames it onto `path`.
// `write` must close every group and dataset it opens (locals do) before it returns.
void write_hdf5_atomically(const std::filesystem::path& path, const std::function<void(const File&)>& write);

// The same for a text file (the XDMF index): `write` streams the whole text into `out`.
void write_text_atomically(const std::filesystem::path& path, const std::function<void(std::ostream& out)>& write);

}  // namespace freeboard::io
