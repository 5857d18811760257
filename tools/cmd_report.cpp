// roverpil report CAMPAIGN_DIR [--paper] [--out DIR]
// The paper's experiment figure for a campaign folder: per terrain class a PNG (success rate,
// path inefficiency, ACE evaluations per cycle, overthink by ACE count and by time, planning time
// per cycle, each with its 95 % interval) and a Markdown report with the tables, drawn by
// tools/report/report.py with Debian's matplotlib (/usr/bin/python3). --paper puts the paper's
// numbers (FACTS §1) beside ours. Exit 0 written, 2 no campaign there, 3 Python or matplotlib
// missing.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "tools/cli.hpp"
#include "tools/command.hpp"

namespace {

int cmd_report(int argc, char** argv) {
  std::string dir, out;
  bool paper = false;
  rp::tools::Cli cli("report",
                     "Figures and a Markdown report of a campaign folder: per class success rate, "
                     "path inefficiency, ACE evaluations per cycle, overthink by ACE count and by "
                     "time, with 95 % intervals. Exit 0 written, 2 no campaign there, 3 Python or "
                     "matplotlib missing.");
  auto& app = cli.app();
  app.add_option("campaign_dir", dir, "a campaign's output folder (campaign.json, trials.csv)")
      ->required()
      ->type_name("DIR");
  app.add_flag("--paper", paper, "draw the paper's numbers (FACTS §1) beside ours");
  app.add_option("--out", out, "where the report goes")
      ->type_name("DIR")
      ->default_str("CAMPAIGN_DIR/report");
  if (const int rc = cli.parse(argc, argv); rc >= 0) return rc;
  if (out.empty()) out = dir + "/report";
  const std::string script = rp::tools::build_dir() + "/tools/report/report.py";
  const char* python = "/usr/bin/python3";
  if (access(python, X_OK) != 0 || access(script.c_str(), R_OK) != 0) {
    std::fprintf(stderr, "roverpil report: needs %s and %s (./roverpil build)\n", python,
                 script.c_str());
    return rp::tools::kInfrastructure;
  }
  std::vector<std::string> args = {python, script, dir, out};
  if (paper) args.push_back("--paper");
  std::vector<char*> argv_c;
  for (auto& a : args) argv_c.push_back(a.data());
  argv_c.push_back(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    execv(python, argv_c.data());
    _exit(127);
  }
  int status = 0;
  if (pid < 0 || waitpid(pid, &status, 0) != pid || !WIFEXITED(status))
    return rp::tools::kInfrastructure;
  const int rc = WEXITSTATUS(status);
  return rc == 0 || rc == 2 ? rc : rp::tools::kInfrastructure;
}

}  // namespace

RP_REGISTER_COMMAND("report", "figures and a Markdown report of a campaign folder (matplotlib)",
                    cmd_report);
