// Running the pdr_import executable from a test (PDR_IMPORT_EXE) and naming its temporary files.
#pragma once

#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <string>

namespace pdr_import_test {

struct ToolRun {
  int status;
  std::string output;  // stdout and stderr
};

inline ToolRun run(const std::string& args) {
  const std::string cmd = std::string(PDR_IMPORT_EXE) + " " + args + " 2>&1";
  ToolRun r{-1, ""};
  FILE* p = popen(cmd.c_str(), "r");
  if (p == nullptr) return r;
  char buf[512];
  while (fgets(buf, sizeof buf, p)) r.output += buf;
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

// A fresh name in /tmp ending in `suffix` (no file made).
inline std::string tempPath(const char* suffix) {
  char name[] = "/tmp/pdr_importXXXXXX";
  const int fd = mkstemp(name);
  ::close(fd);
  std::remove(name);
  return std::string(name) + suffix;
}

}  // namespace pdr_import_test
