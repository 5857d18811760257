#include "tools/run_report.hpp"

#include <fstream>

namespace rp::tools {

namespace {

std::string format(const char* fmt, double a = 0, double b = 0, double c = 0, double d = 0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, fmt, a, b, c, d);
  return buf;
}

}  // namespace

std::string outcome_line(const nlohmann::json& j) {
  if (!j.is_object() || !j.contains("outcome") || !j.contains("planning_time_s")) return "";
  std::string line = "outcome " + j.value("outcome", std::string("?"));
  const std::string detail = j.value("detail", std::string());
  if (!detail.empty()) line += " (" + detail + ")";
  line +=
      format(": drove %.1f m (straight line %.1f m) in %.0f cycles", j.value("path_length_m", 0.0),
             j.value("straight_line_m", 0.0), j.value("cycles", 0.0));
  const auto& pt = j["planning_time_s"];
  const auto& budget = j["budget_s"];
  line += format("; planning p50 %.2f s, p95 %.2f s", pt.value("p50", 0.0), pt.value("p95", 0.0));
  line += " (" + pt.value("clock", std::string("?")) + ")";
  line += format(" against a budget of p50 %.2f s, min %.2f s", budget.value("p50", 0.0),
                 budget.value("min", 0.0));
  line += format("; overthink %.0f %% of cycles by time (stopped %.0f s), %.0f %% by ACE count",
                 100 * j.value("overthink_rate_time", 0.0), j.value("stopped_time_s", 0.0),
                 100 * j.value("overthink_rate_ace", 0.0));
  if (!j.value("complete", true)) line += "\nthe run was cut short: its results are incomplete";
  if (j.contains("expectations_failed") && !j["expectations_failed"].empty()) {
    std::string why;
    for (const auto& w : j["expectations_failed"])
      why += (why.empty() ? "" : "; ") + w.get<std::string>();
    line += "\nexpectations failed: " + why;
  }
  return line;
}

bool print_outcome_line(const std::string& dir, FILE* out) {
  std::ifstream f(dir + "/summary.json");
  const std::string line = outcome_line(nlohmann::json::parse(f, nullptr, false));
  if (line.empty()) return false;
  std::fprintf(out, "%s\n", line.c_str());
  return true;
}

void print_emulator_line(const std::string& dir, FILE* out) {
  std::ifstream sf(dir + "/summary.json"), pf(dir + "/performance.json");
  const auto j = nlohmann::json::parse(sf, nullptr, false);
  const auto p = nlohmann::json::parse(pf, nullptr, false);
  if (j.is_discarded() || p.is_discarded() || !j.contains("emulator")) return;
  std::fprintf(out,
               "emulator: %.0f M instructions, %.1f MIPS, real-time factor %.2f (emulated s per "
               "host s)\n",
               j["emulator"].value("instructions", 0.0) * 1e-6, p.value("emulator_mips", 0.0),
               p.value("realtime_factor", 0.0));
}

}  // namespace rp::tools
