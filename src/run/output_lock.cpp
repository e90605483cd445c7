// The output-folder lock of output_lock.hpp: flock(2) on OUT/run.lock and the holder's record in it.
#include "run/output_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <ctime>
#include <string>

#include "core/error.hpp"

namespace freeboard::run {

namespace {

constexpr const char* lock_name = "run.lock";

std::string host_name() {
  char name[256] = {};
  if (gethostname(name, sizeof name - 1) != 0) return "unknown";
  return name;
}

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm parts{};
  gmtime_r(&now, &parts);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &parts);
  return text;
}

std::string read_all(int descriptor) {
  std::string text;
  char buffer[4096];
  if (lseek(descriptor, 0, SEEK_SET) != 0) return text;
  for (ssize_t got; (got = read(descriptor, buffer, sizeof buffer)) > 0;) text.append(buffer, std::size_t(got));
  return text;
}

// The value of `key=` in the lock file's text; empty when absent.
std::string field(const std::string& text, const std::string& key) {
  const std::string prefix = key + "=";
  for (std::size_t start = 0; start < text.size();) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    if (text.compare(start, prefix.size(), prefix) == 0)
      return text.substr(start + prefix.size(), end - start - prefix.size());
    start = end + 1;
  }
  return "";
}

// "pid 123 on host node1 since 2026-12-22T10:00:00Z (freeboard run case.toml)".
std::string holder_text(const std::string& record) {
  return "pid " + field(record, "pid") + " on host " + field(record, "host") + " since " + field(record, "started") +
         " (" + field(record, "command") + ")";
}

// Whether the record's process is known to have ended: on this host and no process of that pid.
bool holder_has_ended(const std::string& record) {
  if (field(record, "host") != host_name()) return false;
  const std::string pid = field(record, "pid");
  if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos) return true;
  return kill(pid_t(std::stol(pid)), 0) != 0 && errno == ESRCH;
}

// Whether `descriptor` is still the file at `path` (a run ending in between removes and a new run
// recreates it: a lock on the removed file would guard nothing).
bool is_file_at(int descriptor, const std::filesystem::path& path) {
  struct stat opened {
  }, named{};
  return fstat(descriptor, &opened) == 0 && stat(path.c_str(), &named) == 0 && opened.st_dev == named.st_dev &&
         opened.st_ino == named.st_ino;
}

// Opens and flocks `path` without waiting; throws when a live run holds it.
int open_locked(const std::filesystem::path& path, const std::filesystem::path& directory) {
  for (;;) {
    const int descriptor = open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (descriptor < 0)
      throw Error("output folder: cannot open the lock " + path.string() + ": " + std::strerror(errno));
    if (flock(descriptor, LOCK_EX | LOCK_NB) != 0) {
      const int reason = errno;
      const std::string record = read_all(descriptor);
      close(descriptor);
      if (reason == EWOULDBLOCK)
        throw CaseError("output folder " + directory.string() + " is in use by another run: " + holder_text(record) +
                        ", which holds " + path.string() +
                        "; give this run another folder (--out DIR) or wait for that one to end");
      throw Error("output folder: cannot lock " + path.string() + ": " + std::strerror(reason));
    }
    if (is_file_at(descriptor, path)) return descriptor;
    close(descriptor);  // removed by its ending holder between open and flock: take the new file
  }
}

}  // namespace

OutputLock::OutputLock(const std::filesystem::path& directory, const std::string& command_line, bool take_over)
    : m_path(directory / lock_name), m_made_directory(std::filesystem::create_directories(directory)) {
  m_descriptor = open_locked(m_path, directory);
  const std::string record = read_all(m_descriptor);
  if (!field(record, "pid").empty()) {
    const std::string ended =
        holder_has_ended(record) ? ", which is no longer running" : " (its host cannot be asked whether it still runs)";
    if (!take_over) {
      close(m_descriptor);  // the stale record stays for the person to read
      m_descriptor = -1;
      throw CaseError("output folder " + directory.string() + " has a stale lock " + m_path.string() + " of " +
                      holder_text(record) + ended +
                      ": that run ended without releasing it (killed or crashed). Look at the folder, then take "
                      "it over with: " +
                      command_line + " --take-over");
    }
    m_taken_over_from = holder_text(record) + ended;
  }
  const std::string text = "pid=" + std::to_string(getpid()) + "\nhost=" + host_name() + "\nstarted=" + utc_now() +
                           "\ncommand=" + command_line + "\n";
  if (ftruncate(m_descriptor, 0) != 0 || pwrite(m_descriptor, text.data(), text.size(), 0) != ssize_t(text.size()) ||
      fsync(m_descriptor) != 0) {
    const std::string reason = std::strerror(errno);
    release();
    throw Error("output folder: cannot write the lock " + m_path.string() + ": " + reason);
  }
}

OutputLock::~OutputLock() { release(); }

void OutputLock::release() {
  if (m_descriptor < 0) return;
  // Removed while still held, so that a run starting now finds no file or a fresh one of its own.
  unlink(m_path.c_str());
  close(m_descriptor);
  m_descriptor = -1;
  // A folder this lock made and nothing was written into (a run stopped during its set-up).
  std::error_code ignored;
  if (m_made_directory) std::filesystem::remove(m_path.parent_path(), ignored);
}

}  // namespace freeboard::run
