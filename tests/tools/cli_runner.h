#pragma once
// Runs the built freemorph command (FM_FREEMORPH_EXE) in a temporary working directory and
// captures its exit status and streams.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "tests/tools/temp_dir.h"

namespace fm::test {

struct Result {
  int code = -1;
  std::string out, err;
};

// Appends s to a shell command as one single-quoted word.
inline void AppendQuoted(std::string& command, const std::string& s) {
  command += '\'';
  for (char c : s) {
    if (c == '\'')
      command += "'\\''";
    else
      command += c;
  }
  command += '\'';
}

inline bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// Scene files and outputs live in dir/work, the command's working directory; its streams are
// captured beside it so they never show up in a listing of dir/work.
class CliRunner : public ::testing::Test {
 protected:
  void SetUp() override { std::filesystem::create_directory(dir / "work"); }

  std::filesystem::path Work(const std::string& name) const { return dir / "work" / name; }
  std::vector<std::string> WorkNames(const std::string& sub = "") const {
    return dir.Names(sub.empty() ? "work" : "work/" + sub);
  }

  Result Run(const std::vector<std::string>& args) const {
    std::string command = "cd ";
    AppendQuoted(command, (dir / "work").string());
    command += " && ";
    AppendQuoted(command, FM_FREEMORPH_EXE);
    for (const std::string& a : args) {
      command += ' ';
      AppendQuoted(command, a);
    }
    command += " >";
    AppendQuoted(command, (dir / "stdout").string());
    command += " 2>";
    AppendQuoted(command, (dir / "stderr").string());
    const int status = std::system(command.c_str());
    Result r;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = ReadText(dir / "stdout");
    r.err = ReadText(dir / "stderr");
    return r;
  }

  // Starts the command in dir/work without waiting; its streams go to dir/stdout and dir/stderr.
  pid_t Spawn(const std::vector<std::string>& args) const {
    std::vector<std::string> argv = {FM_FREEMORPH_EXE};
    argv.insert(argv.end(), args.begin(), args.end());
    std::vector<char*> pointers;
    for (std::string& a : argv) pointers.push_back(a.data());
    pointers.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, (dir / "stdout").c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, (dir / "stderr").c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addchdir_np(&actions, (dir / "work").c_str());
    pid_t pid = 0;
    const int rc = posix_spawn(&pid, FM_FREEMORPH_EXE, &actions, nullptr, pointers.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    EXPECT_EQ(rc, 0);
    return pid;
  }

  TempDir dir;
};

}  // namespace fm::test
