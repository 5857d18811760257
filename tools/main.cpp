// Entry point of the built CLI; ./roverpil passes every subcommand it does not handle itself here.
#include <algorithm>
#include <cstdio>
#include <cstring>

#include "tools/command.hpp"

namespace rp::tools {

static std::vector<Command>& registry() {
  static std::vector<Command> all;
  return all;
}

const std::vector<Command>& commands() {
  return registry();
}

Registrar::Registrar(const char* name, const char* summary, CommandFn run) {
  registry().push_back({name, summary, run});
}

}  // namespace rp::tools

static void print_usage(FILE* out) {
  std::fprintf(out, "usage: roverpil COMMAND [ARGS...]\n\ncommands:\n");
  auto list = rp::tools::commands();
  std::sort(list.begin(), list.end(),
            [](const auto& a, const auto& b) { return std::strcmp(a.name, b.name) < 0; });
  for (const auto& c : list) std::fprintf(out, "  %-10s %s\n", c.name, c.summary);
  std::fprintf(out, "\n(setup, build, test and demo are handled by the ./roverpil script)\n");
}

int main(int argc, char** argv) {
  if (argc < 2 || !std::strcmp(argv[1], "help") || !std::strcmp(argv[1], "--help")) {
    print_usage(stdout);
    return argc < 2 ? rp::tools::kBadInput : rp::tools::kOk;
  }
  for (const auto& c : rp::tools::commands()) {
    if (!std::strcmp(c.name, argv[1])) return c.run(argc - 1, argv + 1);
  }
  std::fprintf(stderr, "roverpil: unknown command '%s'\n", argv[1]);
  print_usage(stderr);
  return rp::tools::kBadInput;
}
