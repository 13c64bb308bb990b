// Running one of the command-line tools from a test as a process: its exit status and what it
// printed (stdout and stderr together).
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace pdr_localization {
namespace testing {

struct ToolRun {
  int status = -1;  // the exit status; -1: it did not exit (a signal) or did not start
  std::string out;  // stdout and stderr
};

inline ToolRun runTool(const std::string& exe, const std::string& args) {
  ToolRun r;
  FILE* p = popen((exe + " " + args + " 2>&1").c_str(), "r");
  if (p == nullptr) return r;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p)) r.out += buf;
  const int status = pclose(p);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace testing
}  // namespace pdr_localization
