// The lock on a run's output folder: OUT/run.lock, held for the life of the run so that no second run
// writes into the same folder.
//
// The lock is an advisory flock(2) on OUT/run.lock, which also names its holder: its pid, host, start
// time and command line. The kernel releases a flock when its process ends, however it ends, so a
// second run that cannot take it knows the first still runs, and is refused at once naming the holder.
// A run that ends (finished, stopped, failed) removes the file. A file whose lock is free but which
// still names a holder was left by a run that ended without removing it (SIGKILL, a crash, a lost
// machine): that stale lock is reported with the command that takes it over (--take-over), because
// the folder may hold half a story (a run killed while another was being started by hand) that a
// person should look at first.
#pragma once

#include <filesystem>
#include <string>

namespace freeboard::run {

class OutputLock {
 public:
  // Takes the lock of `directory` (created if missing, and removed again with the lock if still empty) for this process, writing `command_line` into it.
  // Throws CaseError (exit 2) when another live run holds it, or when a stale lock is found and
  // `take_over` is false; the message names the holder and, for a stale lock, the command to take it
  // over: `command_line` with --take-over.
  OutputLock(const std::filesystem::path& directory, const std::string& command_line, bool take_over);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

  // What the lock file said of a stale holder this run took over; empty otherwise.
  const std::string& taken_over_from() const { return m_taken_over_from; }

 private:
  void release();

  std::filesystem::path m_path;
  bool m_made_directory = false;
  int m_descriptor = -1;
  std::string m_taken_over_from;
};

}  // namespace freeboard::run
