#include "design/common/output_dir.hpp"

#include <fstream>
#include <sstream>
#include <system_error>
#include <unistd.h>

#include "design/common/errors.hpp"

namespace fs = std::filesystem;

namespace rotorforge {

namespace {

void write_all(const fs::path& p, const std::string& content) {
  std::ofstream f(p, std::ios::binary | std::ios::trunc);
  if (!f) throw InputError(p.string(), 0, "-o", "cannot open for writing");
  f.write(content.data(), static_cast<std::streamsize>(content.size()));
  f.close();
  if (!f) throw InputError(p.string(), 0, "-o", "write failed (disk full?)");
}

}  // namespace

OutputDir::OutputDir(const std::string& dir) : dir_(dir) {
  if (dir.empty()) throw InputError("", 0, "-o", "an output folder is required (-o DIR)");
  std::error_code ec;
  if (fs::exists(dir_, ec)) {
    if (!fs::is_directory(dir_, ec)) throw InputError(dir, 0, "-o", "exists and is not a folder");
  } else {
    fs::create_directories(dir_, ec);
    if (ec) throw InputError(dir, 0, "-o", "cannot create the output folder: " + ec.message());
    created_ = true;
  }
  staging_ = dir_ / (".rotorforge-staging-" + std::to_string(::getpid()));
  fs::create_directory(staging_, ec);
  if (ec || ::access(staging_.c_str(), W_OK) != 0) {
    fs::remove_all(staging_, ec);
    if (created_) fs::remove_all(dir_, ec);
    throw InputError(dir, 0, "-o", "the output folder is not writable");
  }
}

OutputDir::~OutputDir() {
  std::error_code ec;
  fs::remove_all(staging_, ec);
  if (!committed_ && created_) fs::remove_all(dir_, ec);
}

void OutputDir::stage(const std::string& name, const std::string& content) {
  write_all(staging_ / name, content);
}

void OutputDir::commit() {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(staging_, ec)) {
    if (!entry.is_regular_file()) continue;
    const fs::path final_path = dir_ / entry.path().filename();
    fs::rename(entry.path(), final_path, ec);
    if (ec) throw InputError(final_path.string(), 0, "-o", "cannot move into place: " + ec.message());
  }
  committed_ = true;
  fs::remove_all(staging_, ec);
}

void write_file_atomically(const fs::path& path, const std::string& content) {
  const fs::path tmp = path.parent_path() / ("." + path.filename().string() + ".tmp-" + std::to_string(::getpid()));
  write_all(tmp, content);
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw InputError(path.string(), 0, "-o", "cannot move into place");
  }
}

std::string read_text_file(const std::string& path, const std::string& what) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError(path, 0, what, "cannot open the file for reading");
  std::ostringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

}  // namespace rotorforge
