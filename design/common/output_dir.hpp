// All-or-nothing output: files are written into a hidden staging folder inside DIR and
// moved into place by commit(). If the command fails before commit() (an exception
// unwinds), the staging folder is removed, and DIR too when this command created it, so a
// failed run leaves no partial or corrupted output behind (ARCHITECTURE.md, CLI contract).
#pragma once

#include <filesystem>
#include <string>

namespace rotorforge {

class OutputDir {
 public:
  // Creates dir if needed and checks it is writable; throws InputError(-o) otherwise.
  explicit OutputDir(const std::string& dir);
  ~OutputDir();
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  // Writes content as `name` (a plain file name) in the staging folder.
  void stage(const std::string& name, const std::string& content);
  // The staging folder, for tools that write files themselves (gnuplot); every regular
  // file in it is moved into DIR by commit().
  const std::filesystem::path& staging() const noexcept { return staging_; }
  // Moves every staged file into place.
  void commit();

  const std::filesystem::path& path() const noexcept { return dir_; }

 private:
  std::filesystem::path dir_;
  std::filesystem::path staging_;
  bool created_ = false;
  bool committed_ = false;
};

// Writes one file atomically (temp name + rename); throws InputError naming the path.
void write_file_atomically(const std::filesystem::path& path, const std::string& content);
std::string read_text_file(const std::string& path, const std::string& what);

}  // namespace rotorforge
