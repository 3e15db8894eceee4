// Outputs under signals and concurrency, through the executable (docs/bad-input.md class 4):
// SIGINT and SIGTERM at random points of `design` leave the output folder as it was, with no
// staging folder; two commands writing one folder give one success and one clear error.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <random>
#include <thread>

#include "tests/cli/cli_runner.hpp"
#include "tests/reliability/small_design_spec.hpp"

namespace rotorforge::testing {
namespace {

namespace fs = std::filesystem;

// Starts rotorforge with args (split at spaces), stdout and stderr to files in dir.
pid_t spawn(const std::vector<std::string>& args, const fs::path& log) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    FILE* f = std::freopen(log.c_str(), "w", stderr);
    (void)f;
    FILE* g = std::freopen("/dev/null", "w", stdout);
    (void)g;
    std::vector<char*> argv;
    std::string exe = ROTORFORGE_EXE;
    argv.push_back(exe.data());
    std::vector<std::string> copy = args;
    for (std::string& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(exe.c_str(), argv.data());
    ::_exit(127);
  }
  return pid;
}

bool has_staging(const fs::path& dir) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().filename().string().rfind(".rotorforge-", 0) == 0) return true;
  return false;
}

// Waits until dir holds a staging folder (the command is writing) or the process ended.
bool wait_for_staging(const fs::path& dir, pid_t pid, double timeout_s) {
  const auto t0 = std::chrono::steady_clock::now();
  while (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < timeout_s) {
    if (has_staging(dir)) return true;
    int status = 0;
    if (::waitpid(pid, &status, WNOHANG) == pid) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

TEST(OutputSignals, SigintAndSigtermAtRandomPointsOfDesignLeaveTheFolderAsItWas) {
  TempDir d;
  const fs::path spec = d.write("small.yaml", with_paper_vehicle(kSmallDesignSpec));
  std::mt19937 rng(std::random_device{}());
  int interrupted = 0;
  for (int sig : {SIGINT, SIGTERM, SIGINT, SIGTERM}) {
    // GIVEN an output folder with a file in it
    const fs::path out = d.path() / ("out" + std::to_string(interrupted));
    fs::create_directories(out);
    std::ofstream(out / "keep.txt") << "existing output\n";
    // WHEN design runs and gets the signal at a random point after it started writing
    const pid_t pid = spawn({"-q", "design", spec.string(), "-o", out.string()}, d.path() / "log.txt");
    ASSERT_GT(pid, 0);
    const bool writing = wait_for_staging(out, pid, 120);
    std::uniform_int_distribution<int> ms(0, 6000);
    std::this_thread::sleep_for(std::chrono::milliseconds(writing ? ms(rng) : 0));
    ::kill(pid, sig);
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    // THEN, when the signal ended it, the folder holds exactly what it held, and never a
    // staging folder (a run that finished first has its whole output instead)
    EXPECT_FALSE(has_staging(out)) << read_file(d.path() / "log.txt");
    if (WIFSIGNALED(status)) {
      EXPECT_EQ(WTERMSIG(status), sig);
      std::vector<std::string> names;
      for (const auto& e : fs::directory_iterator(out)) names.push_back(e.path().filename().string());
      EXPECT_EQ(names, std::vector<std::string>{"keep.txt"});
      ++interrupted;
    } else {
      ASSERT_TRUE(WIFEXITED(status));
      EXPECT_EQ(WEXITSTATUS(status), 0) << read_file(d.path() / "log.txt");
      EXPECT_TRUE(fs::exists(out / "design.json"));
      ++interrupted;  // counted so that the next folder is fresh
    }
  }
  // A signal to a design into a folder it creates removes that folder again.
  const fs::path fresh = d.path() / "fresh/out";
  const pid_t pid = spawn({"-q", "design", spec.string(), "-o", fresh.string()}, d.path() / "log.txt");
  if (wait_for_staging(fresh, pid, 120)) {
    ::kill(pid, SIGTERM);
    int status = 0;
    ::waitpid(pid, &status, 0);
    if (WIFSIGNALED(status)) {
      EXPECT_FALSE(fs::exists(d.path() / "fresh")) << "the created folders were left";
    }
  } else {
    int status = 0;
    ::waitpid(pid, &status, 0);
  }
}

TEST(OutputSignals, TwoCommandsWritingOneFolderGiveOneSuccessAndOneClearError) {
  TempDir d;
  // A simulation long enough that the second command starts while the first writes.
  // A simulation of some seconds, so that the second command starts (milliseconds after the
  // first one's staging folder appears) while the first writes.
  const fs::path spec = d.write("long.yaml", with_paper_vehicle("simulation:\n  trace_period: 1\nscenarios:\n  - name: long\n"
                                             "    duration: 4000\n    reference: {type: hover, point: [0, 0, 1]}\n"));
  const fs::path out = d.path() / "out";
  const pid_t first = spawn({"-q", "simulate", spec.string(), "--scenario", "long", "-o", out.string()}, d.path() / "first.txt");
  ASSERT_TRUE(wait_for_staging(out, first, 120)) << read_file(d.path() / "first.txt");
  const CliResult second = run_cli("-q simulate " + spec.string() + " --scenario long -o " + out.string());
  int status = 0;
  ASSERT_EQ(::waitpid(first, &status, 0), first);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << read_file(d.path() / "first.txt");
  EXPECT_EQ(second.code, 2) << second.err;
  EXPECT_NE(second.err.find("-o: another rotorforge command is writing into this folder"), std::string::npos) << second.err;
  // The folder holds the first command's output, whole.
  EXPECT_TRUE(fs::exists(out / "trace.csv"));
  EXPECT_TRUE(fs::exists(out / "metrics.json"));
  EXPECT_FALSE(has_staging(out));
}

}  // namespace
}  // namespace rotorforge::testing
