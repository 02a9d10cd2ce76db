#pragma once
// Runs a shell command for tests that drive the real binaries: exit code and combined output.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace kneewalk::testing {

struct CommandRun {
  int code;
  std::string out;  // stdout and stderr
};

inline CommandRun run_command(const std::string& command) {
  FILE* p = popen((command + " 2>&1 </dev/null").c_str(), "r");
  std::string out;
  std::array<char, 4096> buf;
  while (std::fgets(buf.data(), buf.size(), p)) out += buf.data();
  const int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

}  // namespace kneewalk::testing
