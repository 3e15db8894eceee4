// All-or-nothing, exclusive output (ARCHITECTURE.md, CLI contract; docs/bad-input.md, class 4).
//   - Exclusive: the output folder is locked (flock on the folder itself, so no file is added
//     to it) for the command's lifetime; a second command writing the same folder fails at
//     once with a clear error (exit 2) instead of interleaving its files with the first's.
//   - Staged: files are written into a hidden staging folder inside DIR whose name is unique
//     (mkdtemp, not the PID alone: PIDs repeat, PID 1 in every container).
//   - All-or-nothing: commit() moves every staged file into place; if any move fails, the
//     moves already done are undone and the files they replaced restored.
//   - Clean on failure: when the command fails before commit() (an exception unwinds) or is
//     stopped by SIGINT, SIGTERM or SIGHUP (install_output_signal_handling), the staging
//     folder is removed, and the folders this command created are removed only while they
//     are empty: a folder another command wrote into meanwhile is never deleted.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace rotorforge {

class OutputDir {
 public:
  // Creates dir if needed, locks it, creates the staging folder; throws InputError(-o).
  explicit OutputDir(const std::string& dir);
  ~OutputDir();
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  // Writes content as `name` (a plain file name) in the staging folder.
  void stage(const std::string& name, const std::string& content);
  // The path of `name` in the staging folder, for a writer that streams a file there (a
  // trace); `name` must be a plain file name (InputError otherwise).
  std::filesystem::path staged_path(const std::string& name) const;
  // The staging folder, for tools that write files themselves (gnuplot); every regular
  // file in it is moved into DIR by commit().
  const std::filesystem::path& staging() const noexcept { return staging_; }
  // Moves every staged file into place, all or nothing.
  void commit();

  const std::filesystem::path& path() const noexcept { return dir_; }

  // Removes the staging folder and, unless committed, the folders this command created
  // while they are empty. The destructor and the signal thread call it.
  void abandon() noexcept;

 private:
  std::filesystem::path dir_;
  std::filesystem::path staging_;
  std::vector<std::filesystem::path> created_;  // folders this command created, outermost first
  int lock_fd_ = -1;
  bool committed_ = false;
};

// Abandons every live OutputDir: for a process about to end without unwinding its stack
// (a rank stopping all ranks with MPI_Abort), which would otherwise leave its staging folder.
void abandon_live_output_dirs() noexcept;

// Blocks SIGINT, SIGTERM and SIGHUP in the calling thread (and so in every thread it starts
// later) and hands them to one thread that removes the staging folders of the live
// OutputDirs (and the empty folders they created), then ends the process by the same
// signal. Called once, first thing in main().
void install_output_signal_handling();

}  // namespace rotorforge
