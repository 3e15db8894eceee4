// OutputDir (design/common/output_dir.hpp, docs/bad-input.md class 4) as a unit: unique
// staging names, the lock, an all-or-nothing commit, and a failed command that never deletes
// a folder someone else wrote into.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <fstream>
#include <memory>
#include <set>
#include <stdexcept>

#include "design/common/errors.hpp"
#include "design/common/output_dir.hpp"
#include "tests/cli/cli_runner.hpp"

namespace rotorforge {
namespace {

namespace fs = std::filesystem;
using testing::read_file;
using testing::TempDir;

std::set<std::string> entries(const fs::path& p) {
  std::set<std::string> s;
  for (const auto& e : fs::directory_iterator(p)) s.insert(e.path().filename().string());
  return s;
}

TEST(OutputDir, StagingNamesAreUniqueWithinOneProcess) {
  TempDir d;
  std::set<std::string> names;
  for (int i = 0; i < 20; ++i) {
    OutputDir out(d.str() + "/o" + std::to_string(i % 3));
    EXPECT_TRUE(names.insert(out.staging().filename().string()).second) << out.staging();
    EXPECT_EQ(out.staging().parent_path(), out.path());
  }
}

// GIVEN a staging folder left by a killed command whose PID this process now has (PID 1 in
// every container) WHEN this command commits THEN only its own files move in.
TEST(OutputDir, AStaleStagingFolderOfTheSamePidIsNeverCommitted) {
  TempDir d;
  const fs::path stale = d.path() / "out" / (".rotorforge-staging-" + std::to_string(::getpid()));
  fs::create_directories(stale);
  std::ofstream(stale / "design.json") << "stale\n";
  {
    OutputDir out(d.str() + "/out");
    EXPECT_NE(out.staging(), stale);
    out.stage("gains.json", "fresh\n");
    out.commit();
  }
  EXPECT_FALSE(fs::exists(d.path() / "out/design.json"));
  EXPECT_EQ(read_file(d.path() / "out/gains.json"), "fresh\n");
  EXPECT_EQ(read_file(stale / "design.json"), "stale\n") << "another command's folder is not touched";
}

TEST(OutputDir, ASecondWriterOfTheSameFolderGetsAClearErrorAndTheFirstIsUnharmed) {
  TempDir d;
  OutputDir first(d.str() + "/out");
  first.stage("a.txt", "first\n");
  for (const std::string& spelling : {d.str() + "/out", d.str() + "/./out", d.str() + "/out/"}) {
    try {
      OutputDir second(spelling);
      ADD_FAILURE() << "a second writer of " << spelling << " was let in";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("another rotorforge command is writing"), std::string::npos) << e.what();
    }
  }
  first.commit();
  EXPECT_EQ(read_file(d.path() / "out/a.txt"), "first\n");
  EXPECT_EQ(entries(d.path() / "out"), std::set<std::string>{"a.txt"});
}

TEST(OutputDir, AFailedCommandRemovesOnlyWhatItCreatedAlone) {
  TempDir d;
  {
    // GIVEN a folder this command creates (with its parents) WHEN another command writes a
    // file into it meanwhile and this one fails THEN the folder and that file stay.
    OutputDir out(d.str() + "/new/deeper/out");
    out.stage("mine.txt", "x");
    std::ofstream(d.path() / "new/other.txt") << "someone else's\n";
  }
  EXPECT_EQ(read_file(d.path() / "new/other.txt"), "someone else's\n");
  EXPECT_FALSE(fs::exists(d.path() / "new/deeper")) << "the empty folders this command made are removed";
  {
    // AND a folder created and left empty is removed, with its empty parents.
    OutputDir out(d.str() + "/gone/out");
    out.stage("mine.txt", "x");
  }
  EXPECT_FALSE(fs::exists(d.path() / "gone"));
  {
    // AND an existing folder keeps exactly its entries.
    fs::create_directories(d.path() / "kept");
    std::ofstream(d.path() / "kept/keep.txt") << "k";
    OutputDir out(d.str() + "/kept");
    out.stage("mine.txt", "x");
  }
  EXPECT_EQ(entries(d.path() / "kept"), std::set<std::string>{"keep.txt"});
}

TEST(OutputDir, ACommitThatFailsHalfwayChangesNothing) {
  TempDir d;
  fs::create_directories(d.path() / "out");
  std::ofstream(d.path() / "out/a.txt") << "old a\n";
  std::ofstream(d.path() / "out/c.txt") << "old c\n";
  // A non-empty folder where the file b.txt goes: that rename must fail (after a.txt moved).
  fs::create_directories(d.path() / "out/b.txt/blocker");
  {
    OutputDir out(d.str() + "/out");
    out.stage("a.txt", "new a\n");
    out.stage("b.txt", "new b\n");
    out.stage("c.txt", "new c\n");
    EXPECT_THROW(out.commit(), InputError);
  }
  EXPECT_EQ(read_file(d.path() / "out/a.txt"), "old a\n");
  EXPECT_EQ(read_file(d.path() / "out/c.txt"), "old c\n");
  EXPECT_TRUE(fs::is_directory(d.path() / "out/b.txt/blocker"));
  EXPECT_EQ(entries(d.path() / "out"), (std::set<std::string>{"a.txt", "b.txt", "c.txt"}));
}

TEST(OutputDir, NamesThatAreNotPlainFileNamesAreRefused) {
  TempDir d;
  OutputDir out(d.str() + "/out");
  for (const char* name : {"../x", "/tmp/x", "a/b", "..", ".", ""})
    EXPECT_THROW(out.stage(name, "x"), InputError) << name;
  out.commit();
  EXPECT_TRUE(entries(d.path() / "out").empty());
  EXPECT_TRUE(entries(d.path()) == std::set<std::string>{"out"});
}

}  // namespace
}  // namespace rotorforge
