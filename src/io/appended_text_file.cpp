#include "io/appended_text_file.hpp"

#include <fstream>
#include <system_error>
#include <utility>

#include "core/error.hpp"
#include "io/atomic_file.hpp"

namespace freeboard::io {

AppendedTextFile::AppendedTextFile(std::filesystem::path path, std::string head, std::string tail)
    : m_path(std::move(path)), m_head(std::move(head)), m_tail(std::move(tail)) {}

void AppendedTextFile::rewrite(std::span<const std::string> entries) {
  std::uintmax_t length = m_head.size();
  write_text_atomically(m_path, [&](std::ostream& out) {
    out << m_head;
    for (const std::string& entry : entries) {
      out << entry;
      length += entry.size();
    }
    out << m_tail;
  });
  m_has_written = true;
  m_tail_offset = length;
  m_bytes_written += length + m_tail.size();
}

void AppendedTextFile::append(const std::string& entry) {
  if (!m_has_written) {
    rewrite(std::span<const std::string>(&entry, 1));
    return;
  }
  std::error_code error;
  const std::uintmax_t size = std::filesystem::file_size(m_path, error);
  FREEBOARD_CHECK(!error && size == m_tail_offset + m_tail.size(), IoError,
                  "'" << m_path.string() << "' is " << (error ? error.message() : std::to_string(size) + " bytes")
                      << ", not the " << m_tail_offset + m_tail.size() << " bytes last written: cannot append to it");
  std::fstream file(m_path, std::ios::in | std::ios::out | std::ios::binary);
  file.seekp(std::streamoff(m_tail_offset));
  file << entry << m_tail;
  file.close();
  FREEBOARD_CHECK(!file.fail(), IoError, "cannot append to '" << m_path.string() << "'");
  m_tail_offset += entry.size();
  m_bytes_written += entry.size() + m_tail.size();
}

}  // namespace freeboard::io
