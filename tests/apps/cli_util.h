// Helpers for tests that run the executables: a per-test scratch directory and a command
// runner capturing the exit code and stderr (into that directory, so tests may run in
// parallel).
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace braid_test {

namespace fs = std::filesystem;

struct CmdResult {
  int code;
  std::string err;
};

/// Run `cmd` (stdout discarded); stderr is captured through a file in `dir`.
inline CmdResult run_command(const std::string& cmd, const fs::path& dir) {
  const std::string errf = (dir / "cli_stderr.txt").string();
  const int st = std::system((cmd + " > /dev/null 2> " + errf).c_str());
  std::ifstream in(errf);
  std::stringstream ss;
  ss << in.rdbuf();
  std::remove(errf.c_str());
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, ss.str()};
}

/// A scratch directory named after the running test, removed afterwards.
class ScratchTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir = fs::absolute(std::string(info->test_suite_name()) + "_" + info->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir);
  }
  std::string at(const std::string& f) const { return (dir / f).string(); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(at(name)) << text;
    return at(name);
  }
  CmdResult run(const std::string& cmd) const { return run_command(cmd, dir); }
  fs::path dir;
};

}  // namespace braid_test
