// Where this CLI lives (tools/command.hpp): /proc/self/exe, and its build tree.
#include <unistd.h>

#include <climits>
#include <string>

#include "tools/command.hpp"

namespace rp::tools {

std::string self_executable() {
  char buf[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return "roverpil-cli";
  buf[n] = '\0';
  return buf;
}

std::string build_dir() {
  const std::string exe = self_executable();
  const std::string tools = exe.substr(0, exe.rfind('/'));
  return tools.substr(0, tools.rfind('/'));
}

}  // namespace rp::tools
