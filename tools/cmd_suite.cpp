// roverpil suite SUITE.yaml [--jobs N] [--junit FILE] [--out DIR] [--flight MODE]
// Runs a list of scenarios in parallel (each a `roverpil run` process pair on its own DDS
// domain), checks each against its `expect:` bounds, prints a table, writes JUnit XML. Exit: the
// worst of its runs' codes (1 regressed, 2 bad input, 3 could not run); 2 on a malformed suite.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ground/ops/scenario.hpp"
#include "ground/ops/suite_file.hpp"
#include "tools/budget/report.hpp"
#include "tools/campaign/progress.hpp"
#include "tools/cli.hpp"
#include "tools/command.hpp"
#include "tools/run_pool.hpp"

namespace {

using Entry = rp::tools::PoolRun;

std::string xml_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '<')
      o += "&lt;";
    else if (c == '>')
      o += "&gt;";
    else if (c == '&')
      o += "&amp;";
    else if (c == '"')
      o += "&quot;";
    else
      o += c;
  }
  return o;
}

std::string verdict(const Entry& e) {
  if (e.exit_code == 0) return "pass";
  if (e.exit_code == 1) return "REGRESSED";
  if (e.exit_code == 2) return "BAD INPUT";
  return "ERROR";
}

void write_junit(const std::string& path, const std::string& suite, const std::vector<Entry>& all) {
  int failures = 0, errors = 0;
  for (const auto& e : all) {
    if (e.exit_code == 1)
      ++failures;
    else if (e.exit_code != 0)
      ++errors;
  }
  std::ofstream f(path + ".partial");
  f << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuite name=\"" << xml_escape(suite)
    << "\" tests=\"" << all.size() << "\" failures=\"" << failures << "\" errors=\"" << errors
    << "\">\n";
  for (const auto& e : all) {
    // time: the run's emulated (natively: modelled) seconds, not host time, so the file is
    // deterministic; the budgets as properties (tools/budget/report.hpp).
    f << "  <testcase classname=\"" << xml_escape(suite) << "\" name=\"" << xml_escape(e.name)
      << "\"";
    if (e.summary.is_object()) f << " time=\"" << e.summary.value("elapsed_s", 0.0) << "\"";
    f << ">" << rp::tools::budget::junit_properties(e.summary);
    const std::string outcome = e.summary.is_object() ? e.summary.value("outcome", "") : "";
    if (e.exit_code == 1) {
      std::string why;
      for (const auto& w : e.summary["expectations_failed"]) why += w.get<std::string>() + "; ";
      f << "<failure message=\"" << xml_escape(why) << "\">outcome " << xml_escape(outcome)
        << "</failure>";
    } else if (e.exit_code != 0) {
      f << "<error message=\"exit code " << e.exit_code << "\">" << xml_escape(outcome)
        << "</error>";
    }
    f << "</testcase>\n";
  }
  f << "</testsuite>\n";
  f.close();
  std::filesystem::rename(path + ".partial", path);
}

// The JUnit file is written after the whole suite ran: find out now whether it can be.
void check_writable(const std::string& path) {
  if (path.empty()) return;
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw rp::tools::UsageError{"--junit " + path + ": is a directory; give a file name"};
  std::ofstream probe(path + ".partial");
  if (!probe)
    throw rp::tools::UsageError{"--junit " + path + ": cannot be written (does its folder exist?)"};
  probe.close();
  std::filesystem::remove(path + ".partial", ec);
}

int worst_code(const std::vector<Entry>& all) {
  int worst = rp::tools::kOk;
  for (const auto& e : all) worst = std::max(worst, e.exit_code < 0 ? 3 : std::min(e.exit_code, 3));
  return worst;
}

int cmd_suite(int argc, char** argv) {
  std::string path, junit, out, flight;
  double jobs = 2;
  rp::tools::Cli cli("suite",
                     "Runs a suite of scenarios in parallel (each a roverpil run on its own DDS "
                     "domain), checks each against its expect: bounds, prints a table and writes "
                     "JUnit XML. Exit 0 all passed, 1 a scenario regressed, 2 bad input (every "
                     "entry is checked before any runs), 3 a run could not run.");
  cli.app().add_option("suite", path, "the suite file (YAML)")->required()->type_name("FILE");
  cli.number("--jobs", jobs, 1, 64, "runs at a time", true);
  cli.app().add_option("--junit", junit, "also write JUnit XML to FILE")->type_name("FILE");
  cli.app()
      .add_option("--out", out, "output folder")
      ->type_name("DIR")
      ->default_str("out/suite/NAME");
  cli.choice("--flight", flight, {"native", "emulated"}, "override every scenario's flight mode")
      ->default_str("the suite's");
  if (const int rc = cli.parse(argc, argv); rc >= 0) return rc;
  try {
    const rp::ground::Suite suite = rp::ground::load_suite(path);
    check_writable(junit);
    if (flight.empty()) flight = suite.flight;
    if (out.empty()) out = "out/suite/" + suite.name;
    std::vector<Entry> all;
    for (std::size_t i = 0; i < suite.scenarios.size(); ++i) {
      Entry e;
      e.scenario = suite.scenarios[i];
      e.name = suite.names[i];
      e.out = out + "/" + e.name;
      all.push_back(e);
    }
    rp::tools::campaign::ProgressLine line("suite " + suite.name);
    rp::tools::run_all(all, flight, static_cast<int>(jobs),
                       [&](int d, int r, int w) { line.update(d, r, w); });
    std::printf("%-22s %-10s %-20s %7s %9s %9s %9s\n", "scenario", "verdict", "outcome", "cycles",
                "ACE mean", "plan p95", "overthink");
    for (const auto& e : all) {
      const auto& s = e.summary;
      const bool ok = s.is_object() && s.contains("planning_time_s");
      std::printf("%-22s %-10s %-20s %7d %9.0f %8.2fs %8.0f%%\n", e.name.c_str(),
                  verdict(e).c_str(), ok ? s["outcome"].get<std::string>().c_str() : "-",
                  ok ? s["cycles"].get<int>() : 0,
                  ok ? s["ace_evaluations_mean"].get<double>() : 0.0,
                  ok ? s["planning_time_s"]["p95"].get<double>() : 0.0,
                  ok ? 100 * s["overthink_rate_time"].get<double>() : 0.0);
    }
    if (!junit.empty()) write_junit(junit, suite.name, all);
    return worst_code(all);
  } catch (const rp::tools::UsageError& e) {
    std::fprintf(stderr, "roverpil suite: %s\n", e.what.c_str());
    return rp::tools::kBadInput;
  } catch (const rp::ground::ScenarioError& e) {
    std::fprintf(stderr, "roverpil suite: %s\n", e.what());
    return rp::tools::kBadInput;
  }
}

}  // namespace

RP_REGISTER_COMMAND("suite",
                    "run a suite of scenarios in parallel; table, JUnit XML, exit 1 on regression",
                    cmd_suite);
