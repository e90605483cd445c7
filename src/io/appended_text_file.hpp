// AppendedTextFile: a text file of a fixed head, a growing list of entries and a fixed tail (an XML
// document's closing tags), grown in place at a cost that does not depend on its length.
//
// The file on disk is always head + entries + tail. An append writes the new entry over the tail and
// the tail after it, so each append writes only the entry and the tail, and the file is complete again
// as soon as the write returns. A process killed during that one write leaves the file with a cut-off
// entry; `rewrite` (atomic, io/atomic_file.hpp) then writes it whole again from the entries the caller
// still has (a resumed run rebuilds its index this way). Knows nothing of XML.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

namespace freeboard::io {

class AppendedTextFile {
 public:
  AppendedTextFile(std::filesystem::path path, std::string head, std::string tail);

  // Replaces the file by head + entries + tail.
  void rewrite(std::span<const std::string> entries);
  // Adds `entry` before the tail; the first append of an object that has written nothing writes the
  // file whole. Throws IoError when the file cannot be written or no longer has the length last written.
  void append(const std::string& entry);

  const std::filesystem::path& path() const { return m_path; }
  // Bytes written to the file so far, rewrites included.
  std::uintmax_t bytes_written() const { return m_bytes_written; }

 private:
  std::filesystem::path m_path;
  std::string m_head, m_tail;
  bool m_has_written = false;
  std::uintmax_t m_tail_offset = 0;  // where the tail starts
  std::uintmax_t m_bytes_written = 0;
};

}  // namespace freeboard::io
