#include "tools/budget/sweep.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "emulator/timing/profile.hpp"
#include "ground/ops/run_files.hpp"
#include "ground/ops/run_timing.hpp"
#include "ground/ops/scenario.hpp"
#include "ground/ops/strict_yaml.hpp"
#include "tools/campaign/slurm.hpp"
#include "tools/command.hpp"
#include "tools/run_pool.hpp"

namespace rp::tools::budget {

namespace {

using ground::plain;

// One run of the sweep: an axis value and what came of it.
struct Point {
  std::string axis;  // "clock" (Hz), "share" or "reference" (the scenario's own setting)
  double value = 0;
  std::string name;
  int exit_code = -1;
  nlohmann::json summary;
  std::vector<std::string> failed;  // the run's expectations_failed
  bool decisions_same = true, counts_same = true, poses_same = true;
  std::string difference;  // the first decision that differs from the reference run
};

// "150 MHz" / "share 0.5", or as a folder name: "clock_150MHz" / "share_0.5".
std::string label(const std::string& axis, double v, bool folder = false) {
  char buf[64];
  if (axis == "clock")
    std::snprintf(buf, sizeof buf, folder ? "clock_%.6gMHz" : "%.4g MHz", v / 1e6);
  else
    std::snprintf(buf, sizeof buf, folder ? "share_%.6g" : "share %.4g", v);
  return buf;
}

// cycles.csv by column: the decision of each cycle (what the flight commanded), the emulator's
// counts and the poses at capture (true and estimated), so that a run can be compared with the
// reference. The ground's motion depends on the maneuvers, not on when they start or whether the
// rover stopped before one (docs/ground-sim.md, "Motion"): every run of a sweep is comparable,
// and all three stay identical unless the flight decided differently.
struct Cycles {
  std::vector<std::string> decisions, counts, poses;
};

Cycles read_cycles(const std::string& path) {
  std::ifstream f(path);
  std::string line;
  if (!std::getline(f, line)) throw std::runtime_error(path + ": missing or empty");
  std::vector<std::string> header;
  {
    std::istringstream h(line);
    for (std::string c; std::getline(h, c, ',');) header.push_back(c);
  }
  auto is_decision = [](const std::string& c) {
    return c == "cycle" || c == "step" || c == "outcome" || c == "maneuver" || c == "turn_deg" ||
           c == "curvature_1pm" || c == "length_m";
  };
  auto is_count = [](const std::string& c) {
    auto ends = [&](const char* s) {
      const std::string t = s;
      return c.size() > t.size() && c.compare(c.size() - t.size(), t.size(), t) == 0;
    };
    return ends("_cycles") || ends("_instructions") || c == "ace_evaluations";
  };
  auto is_pose = [](const std::string& c) {
    return c == "x_m" || c == "y_m" || c == "heading_deg" || c == "estimate_x_m" ||
           c == "estimate_y_m" || c == "estimate_heading_deg";
  };
  Cycles out;
  while (std::getline(f, line)) {
    std::istringstream l(line);
    std::string d, n, pose, cell;
    for (std::size_t i = 0; std::getline(l, cell, ',') && i < header.size(); ++i) {
      if (is_decision(header[i])) d += header[i] + "=" + cell + " ";
      if (is_count(header[i])) n += cell + ",";
      if (is_pose(header[i])) pose += cell + ",";
    }
    out.decisions.push_back(d);
    out.counts.push_back(n);
    out.poses.push_back(pose);
  }
  return out;
}

void compare(Point& p, const Cycles& ref, const Cycles& got) {
  p.counts_same = ref.counts == got.counts;
  p.poses_same = ref.poses == got.poses;
  p.decisions_same = ref.decisions == got.decisions;
  if (p.decisions_same) return;
  const std::size_t n = std::min(ref.decisions.size(), got.decisions.size());
  for (std::size_t i = 0; i < n; ++i)
    if (ref.decisions[i] != got.decisions[i]) {
      p.difference = "cycle " + std::to_string(i + 1) + ": " + got.decisions[i] + "instead of " +
                     ref.decisions[i];
      return;
    }
  p.difference = std::to_string(got.decisions.size()) + " cycles instead of " +
                 std::to_string(ref.decisions.size());
}

class Sweep {
 public:
  Sweep(const SweepOptions& o, const ground::Scenario& sc, double base_clock)
      : o_(o), sc_(sc), base_clock_(base_clock), base_share_(sc.timing.nav_cpu_share) {}

  // Runs the points, `jobs` at a time through the pool, and keeps them.
  void run(std::vector<Point> points) {
    std::vector<PoolRun> pool;
    std::vector<std::size_t> to_run;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const Point& p = points[i];
      PoolRun r;
      r.scenario = o_.scenario;
      r.name = p.name;
      r.out = o_.out + "/runs/" + p.name;
      r.args = {"--clock-hz", plain(clock_of(p)), "--nav-cpu-share", plain(share_of(p))};
      pool.push_back(r);
      if (!reuse(points[i], r.out)) to_run.push_back(i);
    }
    std::vector<PoolRun> fresh;
    for (std::size_t i : to_run) fresh.push_back(pool[i]);
    if (o_.slurm) {
      campaign::SlurmOptions so;
      so.out_dir = o_.out;
      so.name = "sweep-" + sc_.name;
      so.partition = o_.partition;
      so.cpus_per_task = 2;  // emulated: the ground and the emulator are both busy
      std::fprintf(stderr, "sweep %s: %zu runs as a Slurm job array, waiting for it\n",
                   sc_.name.c_str(), fresh.size());
      if (campaign::run_and_wait_on_slurm(fresh, "emulated", so) != kOk)
        throw std::runtime_error("Slurm did not run the sweep's runs (see above)");
    } else {
      run_all(fresh, "emulated", o_.jobs, [&](int done, int running, int waiting) {
        std::fprintf(stderr, "sweep %s: %zu runs done, %d running, %d to go\n", sc_.name.c_str(),
                     all_.size() + done, running, waiting);
      });
    }
    for (std::size_t k = 0; k < to_run.size(); ++k) {
      Point& p = points[to_run[k]];
      p.exit_code = fresh[k].exit_code;
      p.summary = fresh[k].summary;
      if (p.exit_code >= 2 || !p.summary.is_object())
        throw std::runtime_error("the run " + fresh[k].out + " could not run (exit " +
                                 std::to_string(p.exit_code) + ")");
      for (const auto& w : p.summary["expectations_failed"]) p.failed.push_back(w);
    }
    for (std::size_t i = 0; i < points.size(); ++i) {
      cycles_.push_back(read_cycles(pool[i].out + "/cycles.csv"));
      all_.push_back(points[i]);
    }
  }

  // A complete run already in its folder at the same clock and share (an interrupted sweep run
  // again): runs are deterministic, so it is re-checked against the scenario's expectations as
  // they are now instead of being rerun.
  bool reuse(Point& p, const std::string& dir) const {
    std::ifstream f(dir + "/summary.json");
    const auto j = nlohmann::json::parse(f, nullptr, false);
    if (j.is_discarded() || !j.value("complete", false) || !j.contains("emulator") ||
        j["emulator"].value("clock_hz", 0.0) != clock_of(p) ||
        j.value("scenario", std::string()) != sc_.name || j.value("seed", 0ull) != sc_.seed)
      return false;
    std::ifstream c(dir + "/cycles.csv");
    std::string header, row;
    if (!std::getline(c, header) || !std::getline(c, row)) return false;
    try {
      const ground::TimingSeries series = ground::read_timing_series(dir);
      std::istringstream h(header), r(row);
      std::string name, cell;
      while (std::getline(h, name, ',') && std::getline(r, cell, ','))
        if (name == "nav_cpu_share" && std::stod(cell) != share_of(p)) return false;
      p.summary = j;
      p.failed.clear();
      const std::string outcome = j.value("outcome", std::string());
      if (!sc_.expect.outcome.empty() && outcome != sc_.expect.outcome)
        p.failed.push_back("outcome " + outcome + " != " + sc_.expect.outcome);
      for (const auto& b : ground::check_budgets(sc_.expect.budgets, series))
        if (!b.met) p.failed.push_back(ground::unmet_text(b));
      p.exit_code = p.failed.empty() ? 0 : 1;
      std::fprintf(stderr, "sweep %s: %s reused from %s\n", sc_.name.c_str(), p.name.c_str(),
                   dir.c_str());
      return true;
    } catch (const std::exception&) {
      return false;
    }
  }

  // Every run's decisions and counts against the reference's (the first run).
  void compare_all() {
    for (std::size_t i = 0; i < all_.size(); ++i) compare(all_[i], cycles_[0], cycles_[i]);
  }

  // The lowest passing and the highest failing value below it on one axis (the reference
  // counts on both), as indices into all(); -1 for none.
  void bracket(const std::string& axis, int& pass, int& fail) const {
    pass = fail = -1;
    auto value = [&](int i) { return value_on(axis, i); };
    auto on = [&](int i) { return all_[i].axis == axis || all_[i].axis == "reference"; };
    const int n = static_cast<int>(all_.size());
    for (int i = 0; i < n; ++i)
      if (on(i) && all_[i].exit_code == 0 && (pass < 0 || value(i) < value(pass))) pass = i;
    for (int i = 0; i < n; ++i)
      if (on(i) && all_[i].exit_code != 0 && (pass < 0 || value(i) < value(pass)) &&
          (fail < 0 || value(i) > value(fail)))
        fail = i;
  }

  double value_on(const std::string& axis, int i) const {
    return axis == "clock" ? clock_of(all_[i]) : share_of(all_[i]);
  }
  double clock_of(const Point& p) const { return p.axis == "clock" ? p.value : base_clock_; }
  double share_of(const Point& p) const { return p.axis == "share" ? p.value : base_share_; }
  const std::vector<Point>& all() const { return all_; }

 private:
  const SweepOptions& o_;
  const ground::Scenario& sc_;
  double base_clock_, base_share_;
  std::vector<Cycles> cycles_;
  std::vector<Point> all_;
};

// How much slower than the reference's every cycle may become (planning and phases scaled by s,
// stops recomputed against the same per-cycle budgets) and still meet every budget: the
// prediction that seeds the bisection, exact if the cycle counts and the decisions do not change
// with the timing — which the runs then check. Bisected in software; 1 when even s = 1 fails.
double predicted_scale(const ground::BudgetSet& budgets, const ground::TimingSeries& ref) {
  auto meets = [&](double s) {
    ground::TimingSeries t = ref;
    for (auto& r : t.rows) {
      r.planning_s *= s;
      for (double& ph : r.phase_s) ph *= s;
      r.stopped_s = std::max(0.0, r.planning_s - r.budget_s);
    }
    for (const auto& b : ground::check_budgets(budgets, t))
      if (!b.met) return false;
    return true;
  };
  double lo = 1, hi = 1000;
  if (!meets(lo)) return 1;
  for (int i = 0; i < 60; ++i) (meets((lo + hi) / 2) ? lo : hi) = (lo + hi) / 2;
  return lo;
}

// One bisected axis and its bracket (indices into Sweep::all(); -1 for none).
struct Axis {
  std::string name;
  double lo, hi, resolution;
  int pass = -1, fail = -1;
};

Point point(const std::string& axis, double v) {
  Point p;
  p.axis = axis;
  p.value = v;
  p.name = axis == "reference" ? "reference" : label(axis, v, true);
  return p;
}

std::string why_failed(const Point& p) {
  std::string w;
  for (const auto& f : p.failed) w += (w.empty() ? "" : "; ") + f;
  return w;
}

// The budget with the least margin relative to its limit: what binds a passing run.
std::string tightest(const Point& p) {
  const auto& b = p.summary.value("budgets", nlohmann::json::object());
  std::string best;
  double best_rel = INFINITY;
  for (const auto& r : b.value("checked", nlohmann::json::array())) {
    if (!r["margin"].is_number()) continue;
    const double limit = std::fabs(r["limit"].get<double>());
    const double rel = r["margin"].get<double>() / (limit > 0 ? limit : 1.0);
    if (rel < best_rel) {
      best_rel = rel;
      char buf[160];
      std::snprintf(buf, sizeof buf, "%s %.4g (limit %.4g, margin %.3g)",
                    r["budget"].get<std::string>().c_str(), r["value"].get<double>(),
                    r["limit"].get<double>(), r["margin"].get<double>());
      best = buf;
    }
  }
  return best;
}

std::string axis_result(const Axis& a, const Sweep& s) {
  const std::string what = a.name == "clock" ? "slowest clock" : "smallest CPU share";
  auto at = [&](int i) { return label(a.name, s.value_on(a.name, i)); };
  if (a.pass < 0)
    return what + ": none in range; " + at(a.fail) + " fails (" + why_failed(s.all()[a.fail]) + ")";
  const Point& pass = s.all()[a.pass];
  if (a.fail < 0)
    return what + ": below the range; " + at(a.pass) +
           ", its lowest value, still meets every expectation (tightest: " + tightest(pass) + ")";
  const Point& fail = s.all()[a.fail];
  return what + " that meets every expectation: " + at(a.pass) + " (run " + pass.name +
         "; tightest: " + tightest(pass) + "); " + at(a.fail) + " does not (run " + fail.name +
         ": " + why_failed(fail) + ")";
}

nlohmann::ordered_json point_json(const Point& p) {
  nlohmann::ordered_json j = {{"run", "runs/" + p.name},
                              {"axis", p.axis},
                              {"value", p.value},
                              {"met", p.exit_code == 0},
                              {"failed", p.failed},
                              {"tightest", tightest(p)},
                              {"decisions_identical", p.decisions_same},
                              {"counts_identical", p.counts_same},
                              {"poses_identical", p.poses_same}};
  if (!p.difference.empty()) j["difference"] = p.difference;
  if (p.summary.is_object()) {
    j["planning_p95_s"] = p.summary["planning_time_s"].value("p95", 0.0);
    j["overthink_rate_time"] = p.summary.value("overthink_rate_time", 0.0);
  }
  return j;
}

}  // namespace

int sweep(const SweepOptions& o_in) {
  SweepOptions o = o_in;
  ground::Scenario sc;
  double base_clock = 0;
  try {
    sc = ground::load_scenario(o.scenario);
    base_clock = emu::timing::load_profile(sc.emulator_profile).clock_hz;
  } catch (const ground::ScenarioError& e) {
    throw UsageError{e.what()};
  } catch (const std::exception& e) {
    throw UsageError{o.scenario + ":" + std::to_string(sc.emulator_profile_line) +
                     ": key 'emulator_profile': " + e.what()};
  }
  if (sc.expect.budgets.budgets.empty() && sc.expect.outcome.empty())
    throw UsageError{o.scenario + ": no expect: block (budgets or outcome) to sweep against"};
  if (!(o.clock_lo_hz < o.clock_hi_hz) || !(o.share_lo < o.share_hi))
    throw UsageError{"--clock-mhz and --share: the low end must be below the high end"};
  if (o.out.empty()) o.out = "out/sweep/" + (sc.name.empty() ? "scenario" : sc.name);
  std::filesystem::create_directories(o.out + "/runs");
  Sweep s(o, sc, base_clock);
  Axis clock{"clock", o.clock_lo_hz, o.clock_hi_hz, o.clock_resolution_hz};
  Axis share{"share", o.share_lo, o.share_hi, o.share_resolution};
  // The reference (the scenario's own setting) first; from its cycles, the predicted threshold
  // of each axis, and a bracket of one resolution around it; then bisection from whatever those
  // runs found (with the range's low end when nothing below the prediction failed).
  s.run({point("reference", 0)});
  std::vector<Point> round;
  if (s.all()[0].exit_code == 0) {
    const double scale =
        predicted_scale(sc.expect.budgets, ground::read_timing_series(o.out + "/runs/reference"));
    const double pred_clock = base_clock / scale, pred_share = sc.timing.nav_cpu_share / scale;
    std::printf("%s: predicted from the reference: %s, share %.4g\n", sc.name.c_str(),
                label("clock", pred_clock).c_str(), pred_share);
    for (const auto& [a, pred] :
         {std::pair<Axis*, double>{&clock, pred_clock}, {&share, pred_share}})
      for (double v : {pred - a->resolution / 2, pred + a->resolution / 2}) {
        v = std::round(v / (a->resolution / 100)) * (a->resolution / 100);  // a readable value
        if (v > a->lo && v < (a == &clock ? base_clock : sc.timing.nav_cpu_share))
          round.push_back(point(a->name, v));
      }
  }
  while (!round.empty()) {
    s.run(round);
    round.clear();
    for (Axis* a : {&clock, &share}) {
      s.bracket(a->name, a->pass, a->fail);
      if (a->pass < 0) continue;
      const double hi = s.value_on(a->name, a->pass);
      if (a->fail < 0) {  // nothing below failed yet: try the range's low end
        if (hi > a->lo) round.push_back(point(a->name, a->lo));
        continue;
      }
      const double lo = s.value_on(a->name, a->fail);
      if (hi - lo <= a->resolution * (1 + 1e-9)) continue;
      // Both axes at once, each given the pool's slots it can use.
      const int k = std::max(1, o.jobs / 2);
      for (int i = 1; i <= k; ++i) round.push_back(point(a->name, lo + (hi - lo) * i / (k + 1)));
    }
  }
  for (Axis* a : {&clock, &share}) s.bracket(a->name, a->pass, a->fail);
  s.compare_all();
  const Point& reference = s.all()[0];
  if (reference.exit_code != 0) {
    std::printf("%s fails at its own setting (%s, share %.4g): %s\n", sc.name.c_str(),
                label("clock", base_clock).c_str(), sc.timing.nav_cpu_share,
                why_failed(reference).c_str());
    return kExpectationFailed;
  }
  bool same = true, poses = true, counts = true;
  for (const Point& p : s.all()) {
    same = same && p.decisions_same;
    poses = poses && p.poses_same;
    counts = counts && p.counts_same;
  }
  nlohmann::ordered_json j;
  j["scenario"] = sc.name;
  j["reference"] = {{"clock_hz", base_clock}, {"nav_cpu_share", sc.timing.nav_cpu_share}};
  j["clock"] = axis_result(clock, s);
  j["share"] = axis_result(share, s);
  j["decisions_identical"] = same;
  j["poses_identical"] = poses;
  j["counts_identical"] = counts;
  nlohmann::ordered_json runs = nlohmann::ordered_json::array();
  for (const Point& p : s.all()) runs.push_back(point_json(p));
  j["runs"] = runs;
  ground::write_atomically(o.out + "/sweep.json", j.dump(2) + "\n");
  std::printf("%-22s %-10s %8s %10s %10s  %s\n", "run", "verdict", "p95 [s]", "overthink",
              "decisions", "failed");
  for (const Point& p : s.all())
    std::printf("%-22s %-10s %8.3f %9.0f%% %10s  %s\n", p.name.c_str(),
                p.exit_code == 0 ? "met" : "FAILED", p.summary["planning_time_s"].value("p95", 0.0),
                100 * p.summary.value("overthink_rate_time", 0.0),
                p.decisions_same ? "same" : "DIFFER", why_failed(p).c_str());
  std::printf("%s: %s\n%s: %s\n", sc.name.c_str(), j["clock"].get<std::string>().c_str(),
              sc.name.c_str(), j["share"].get<std::string>().c_str());
  std::printf(
      "%s: decisions %s, poses %s, emulator counts %s across the %zu runs (the "
      "reference: %s, share %.4g)%s\n",
      sc.name.c_str(), same ? "identical" : "NOT identical", poses ? "identical" : "NOT identical",
      counts ? "identical" : "NOT identical", s.all().size(), label("clock", base_clock).c_str(),
      sc.timing.nav_cpu_share, same && poses && counts ? ": only time changed" : "");
  for (const Point& p : s.all())
    if (!p.decisions_same) std::printf("  %s: %s\n", p.name.c_str(), p.difference.c_str());
  std::printf("wrote %s/sweep.json\n", o.out.c_str());
  return same ? kOk : kExpectationFailed;
}

}  // namespace rp::tools::budget
