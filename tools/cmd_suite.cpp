// roverpil suite SUITE.yaml [--jobs N] [--junit FILE] [--out DIR]
// Runs a list of scenarios in parallel (each a `roverpil run` process pair on its own DDS
// domain), checks each against its `expect:` bounds, prints a table, writes JUnit XML, and exits
// 1 if any scenario regressed, 3 if any could not run, 2 on a malformed suite.
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tools/args.hpp"
#include "tools/command.hpp"
#include "tools/run_pool.hpp"

namespace {

using Entry = rp::tools::PoolRun;

std::vector<std::string> load_suite(const std::string& path, std::string* name,
                                    std::string* flight) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw rp::tools::UsageError{path + ": cannot read the file"};
  } catch (const YAML::Exception& e) {
    throw rp::tools::UsageError{path + ":" + std::to_string(e.mark.line + 1) +
                                ": malformed YAML: " + e.msg};
  }
  if (!root.IsMap()) throw rp::tools::UsageError{path + ": expected a mapping"};
  std::vector<std::string> list;
  const std::filesystem::path base = std::filesystem::path(path).parent_path();
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    const int line = kv.first.Mark().line + 1;
    const std::string where = path + ":" + std::to_string(line) + ": key '" + key + "': ";
    if (key == "version") {
      if (kv.second.as<std::string>() != "1")
        throw rp::tools::UsageError{where + "this build reads version 1"};
    } else if (key == "name") {
      *name = kv.second.as<std::string>();
    } else if (key == "flight") {
      *flight = kv.second.as<std::string>();
      if (*flight != "native" && *flight != "emulated")
        throw rp::tools::UsageError{where + "native or emulated"};
    } else if (key == "scenarios") {
      if (!kv.second.IsSequence())
        throw rp::tools::UsageError{where + "expected a list of scenario files"};
      for (const auto& s : kv.second)
        list.push_back((base / s.as<std::string>()).lexically_normal().string());
    } else {
      throw rp::tools::UsageError{where + "unknown key"};
    }
  }
  if (list.empty()) throw rp::tools::UsageError{path + ": key 'scenarios': required, non-empty"};
  return list;
}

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
    f << "  <testcase classname=\"" << xml_escape(suite) << "\" name=\"" << xml_escape(e.name)
      << "\">";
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

int cmd_suite(int argc, char** argv) {
  try {
    rp::tools::Args a(argc, argv, {"jobs", "junit", "out"}, {});
    if (a.positional().size() != 1) throw rp::tools::UsageError{"expected one SUITE.yaml"};
    std::string name = "suite", flight;
    const auto scenarios = load_suite(a.positional()[0], &name, &flight);
    const int jobs = std::max(1, static_cast<int>(a.number("jobs", 2)));
    const std::string out = a.get("out", "out/suite/" + name);
    std::vector<Entry> all;
    for (const auto& s : scenarios) {
      Entry e;
      e.scenario = s;
      e.name = std::filesystem::path(s).stem().string();
      e.out = out + "/" + e.name;
      all.push_back(e);
    }
    rp::tools::run_all(all, flight, jobs);
    std::printf("%-22s %-10s %-20s %7s %9s %9s %9s\n", "scenario", "verdict", "outcome", "cycles",
                "ACE mean", "plan p95", "overthink");
    int worst = rp::tools::kOk;
    for (const auto& e : all) {
      const auto& s = e.summary;
      const bool ok = s.is_object() && s.contains("planning_time_s");
      std::printf("%-22s %-10s %-20s %7d %9.0f %8.2fs %8.0f%%\n", e.name.c_str(),
                  verdict(e).c_str(), ok ? s["outcome"].get<std::string>().c_str() : "-",
                  ok ? s["cycles"].get<int>() : 0,
                  ok ? s["ace_evaluations_mean"].get<double>() : 0.0,
                  ok ? s["planning_time_s"]["p95"].get<double>() : 0.0,
                  ok ? 100 * s["overthink_rate_time"].get<double>() : 0.0);
      if (e.exit_code == 1 && worst == rp::tools::kOk) worst = rp::tools::kExpectationFailed;
      if (e.exit_code > 1) worst = rp::tools::kInfrastructure;
    }
    if (a.has("junit")) write_junit(a.get("junit", ""), name, all);
    return worst;
  } catch (const rp::tools::UsageError& e) {
    std::fprintf(stderr, "roverpil suite: %s\n", e.what.c_str());
    return rp::tools::kBadInput;
  }
}

}  // namespace

RP_REGISTER_COMMAND("suite",
                    "run a suite of scenarios in parallel; table, JUnit XML, exit 1 on regression",
                    cmd_suite);
