#include "design/common/output_dir.hpp"

#include <fcntl.h>
#include <pthread.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <mutex>
#include <system_error>
#include <thread>

#include "design/common/errors.hpp"
#include "design/common/text_checks.hpp"

namespace fs = std::filesystem;

namespace rotorforge {

namespace {

// The live output folders, for the signal thread. The mutex also makes a commit and a
// clean-up after a signal exclude each other: a signal during commit() waits for it.
std::mutex& registry_mutex() {
  static std::mutex m;
  return m;
}
std::vector<OutputDir*>& registry() {
  static std::vector<OutputDir*> r;
  return r;
}

void write_all(const fs::path& p, const std::string& content) {
  std::ofstream f(p, std::ios::binary | std::ios::trunc);
  if (!f) throw InputError(p.string(), 0, "-o", "cannot open for writing");
  f.write(content.data(), static_cast<std::streamsize>(content.size()));
  f.close();
  if (!f) throw InputError(p.string(), 0, "-o", "write failed (disk full?)");
}

// A fresh folder `<parent>/<prefix>XXXXXX` with a random, unused suffix.
fs::path make_unique_folder(const fs::path& parent, const std::string& prefix) {
  std::string tmpl = (parent / (prefix + std::to_string(::getpid()) + "-XXXXXX")).string();
  if (!::mkdtemp(tmpl.data())) return {};
  return fs::path(tmpl);
}

void remove_created(const std::vector<fs::path>& created) noexcept {
  // Innermost first; rmdir removes a folder only while it is empty.
  for (auto it = created.rbegin(); it != created.rend(); ++it) ::rmdir(it->c_str());
}

}  // namespace

OutputDir::OutputDir(const std::string& dir) : dir_(dir) {
  if (dir.empty()) throw InputError("", 0, "-o", "an output folder is required (-o DIR)");
  std::error_code ec;
  if (fs::exists(dir_, ec)) {
    if (!fs::is_directory(dir_, ec)) throw InputError(dir, 0, "-o", "exists and is not a folder");
  } else {
    // Create the missing folders one by one, remembering which this command made.
    std::vector<fs::path> missing;
    for (fs::path p = fs::absolute(dir_, ec); !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
      missing.push_back(p);
      if (p == p.parent_path()) break;
    }
    std::reverse(missing.begin(), missing.end());
    for (const fs::path& p : missing) {
      if (::mkdir(p.c_str(), 0777) == 0) {
        created_.push_back(p);
      } else if (errno != EEXIST) {  // EEXIST: another command made it meanwhile
        const std::string why = std::strerror(errno);
        remove_created(created_);
        throw InputError(dir, 0, "-o", "cannot create the output folder: " + why);
      }
    }
  }
  lock_fd_ = ::open(dir_.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (lock_fd_ < 0) {
    const std::string why = std::strerror(errno);
    remove_created(created_);
    throw InputError(dir, 0, "-o", "cannot open the output folder: " + why);
  }
  if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
    ::close(lock_fd_);
    lock_fd_ = -1;
    remove_created(created_);
    throw InputError(dir, 0, "-o",
                     "another rotorforge command is writing into this folder (it holds the folder's lock); "
                     "wait for it to finish or choose another -o");
  }
  staging_ = make_unique_folder(dir_, ".rotorforge-staging-");
  if (staging_.empty() || ::access(staging_.c_str(), W_OK) != 0) {
    if (!staging_.empty()) fs::remove_all(staging_, ec);
    staging_.clear();
    ::close(lock_fd_);
    lock_fd_ = -1;
    remove_created(created_);
    throw InputError(dir, 0, "-o", "the output folder is not writable");
  }
  std::lock_guard<std::mutex> g(registry_mutex());
  registry().push_back(this);
}

void OutputDir::abandon() noexcept {
  // After a signal the command's other threads (and a gnuplot it started) may still create
  // files in the staging folder while it is removed: remove again until it is gone.
  for (int attempt = 0; !staging_.empty() && attempt < 200; ++attempt) {
    std::error_code ec;
    fs::remove_all(staging_, ec);
    if (!fs::exists(staging_, ec)) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (!committed_) remove_created(created_);
}

OutputDir::~OutputDir() {
  std::lock_guard<std::mutex> g(registry_mutex());
  auto& r = registry();
  r.erase(std::remove(r.begin(), r.end(), this), r.end());
  abandon();
  if (lock_fd_ >= 0) ::close(lock_fd_);  // releases the lock
}

fs::path OutputDir::staged_path(const std::string& name) const {
  if (const std::string p = plain_file_name_problem(name); !p.empty())
    throw InputError((dir_ / name).string(), 0, "-o", "refusing to write outside the output folder: " + p);
  return staging_ / name;
}

void OutputDir::stage(const std::string& name, const std::string& content) { write_all(staged_path(name), content); }

void OutputDir::commit() {
  std::lock_guard<std::mutex> g(registry_mutex());
  std::error_code ec;
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(staging_, ec))
    if (entry.is_regular_file()) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  // Files that the commit replaces are kept (hard links) until every move succeeded.
  const fs::path backup = make_unique_folder(dir_, ".rotorforge-backup-");
  if (backup.empty()) throw InputError(dir_.string(), 0, "-o", "cannot prepare the commit: " + std::string(std::strerror(errno)));
  std::vector<std::string> moved;
  std::vector<bool> had_old(names.size(), false);
  auto undo = [&]() {
    for (std::size_t i = moved.size(); i-- > 0;) {
      const fs::path target = dir_ / moved[i];
      const std::size_t k = static_cast<std::size_t>(std::find(names.begin(), names.end(), moved[i]) - names.begin());
      std::error_code e;
      if (had_old[k]) fs::rename(backup / moved[i], target, e);
      else fs::remove(target, e);
    }
    fs::remove_all(backup, ec);
  };
  for (std::size_t i = 0; i < names.size(); ++i) {
    const fs::path target = dir_ / names[i];
    // link() does not follow a symbolic link: a link in DIR is replaced, never written through.
    if (::link(target.c_str(), (backup / names[i]).c_str()) == 0) {
      had_old[i] = true;
    } else if (errno != ENOENT && errno != EPERM) {
      // The file it would replace cannot be kept for an undo (EPERM: a folder, whose rename
      // below fails anyway): stop before anything changes further.
      const std::string why = std::strerror(errno);
      undo();
      throw InputError(target.string(), 0, "-o", "cannot move into place (nothing was changed): " + why);
    }
    fs::rename(staging_ / names[i], target, ec);
    if (ec) {
      const std::string why = ec.message();
      undo();
      throw InputError(target.string(), 0, "-o", "cannot move into place (nothing was changed): " + why);
    }
    moved.push_back(names[i]);
  }
  committed_ = true;
  fs::remove_all(backup, ec);
  fs::remove_all(staging_, ec);
}

namespace {

void unblock_in_child() {
  sigset_t s;
  sigemptyset(&s);
  sigaddset(&s, SIGINT);
  sigaddset(&s, SIGTERM);
  sigaddset(&s, SIGHUP);
  ::pthread_sigmask(SIG_UNBLOCK, &s, nullptr);
}

}  // namespace

void abandon_live_output_dirs() noexcept {
  std::lock_guard<std::mutex> g(registry_mutex());
  for (OutputDir* d : registry()) d->abandon();
}

void install_output_signal_handling() {
  static std::once_flag once;
  std::call_once(once, [] {
    sigset_t s;
    sigemptyset(&s);
    sigaddset(&s, SIGINT);
    sigaddset(&s, SIGTERM);
    sigaddset(&s, SIGHUP);
    ::pthread_sigmask(SIG_BLOCK, &s, nullptr);
    // Programs this one starts (gnuplot) get the signals as usual.
    ::pthread_atfork(nullptr, nullptr, unblock_in_child);
    std::thread([s]() {
      int sig = 0;
      while (::sigwait(&s, &sig) != 0) {
      }
      {
        std::lock_guard<std::mutex> g(registry_mutex());
        for (OutputDir* d : registry()) d->abandon();
      }
      std::signal(sig, SIG_DFL);
      unblock_in_child();
      std::raise(sig);
      std::_Exit(128 + sig);
    }).detach();
  });
}

}  // namespace rotorforge
