// roverpil dataset CAMPAIGN.yaml [--maps N] [--out DIR] [--jobs J] [--terrains K]
// The learned heuristic's training set (docs/learned.md, "Dataset"), as the paper gathered its
// own: baseline closed-loop runs on the campaign's random terrains (both classes), N heightmaps
// sampled per run, each labelled with the flight's own ACE verdict at every label cell x 8
// headings. One file per terrain (DIR/terrains/NAME.rpds, written atomically); a terrain whose
// file exists is skipped, so an interrupted generation resumes where it stopped. Split by terrain:
// every fifth trial of a class (index % 5 == 0) is validation. Exit 0 all terrains done, 2 bad
// input, 3 a run or replay failed (the others are kept).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "flight/ace/ace.hpp"
#include "ground/ops/campaign_file.hpp"
#include "ground/ops/run_files.hpp"
#include "ground/ops/scenario.hpp"
#include "interfaces/codec/messages.hpp"
#include "tools/campaign_trials.hpp"
#include "tools/cli.hpp"
#include "tools/command.hpp"
#include "tools/dataset.hpp"
#include "tools/run_pool.hpp"

namespace {

namespace fs = std::filesystem;
using rp::tools::Trial;
using rp::tools::UsageError;

// The trials of the campaign's baseline variant, classes interleaved (trial 0 of every class,
// then trial 1, ...), so that a partial dataset holds both classes.
std::vector<Trial> dataset_trials(const rp::ground::Campaign& c, const rp::ground::Variant** v) {
  const auto it = std::find_if(c.variants.begin(), c.variants.end(),
                               [](const rp::ground::Variant& x) { return x.heuristic == "none"; });
  if (it == c.variants.end())
    throw UsageError{
        "the dataset comes from baseline runs: the campaign needs a variant with "
        "heuristic none"};
  *v = &*it;
  std::vector<Trial> out;
  for (const Trial& t : rp::tools::make_trials(c))
    if (t.variant == it->name) out.push_back(t);
  std::stable_sort(out.begin(), out.end(),
                   [](const Trial& a, const Trial& b) { return a.index < b.index; });
  return out;
}

std::string file_text(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
}

// DIR/dataset.json: what the folder holds. A resumed generation must be the same one.
nlohmann::ordered_json manifest(const rp::ground::Campaign& c, const std::string& campaign_text,
                                int maps, std::size_t terrains) {
  nlohmann::ordered_json j;
  j["format"] = "roverpil learned-heuristic dataset (docs/learned.md)";
  j["version"] = rp::tools::kDatasetVersion;
  j["campaign"] = c.name;
  j["campaign_crc32"] = rp::msg::crc32(reinterpret_cast<const std::uint8_t*>(campaign_text.data()),
                                       campaign_text.size());
  j["seed"] = c.seed;
  j["goal_m"] = c.goal_m;
  j["flight"] = c.flight;
  j["maps_per_terrain"] = maps;
  j["ace_revision"] = rp::flight::kAceRevision;  // the labels' ACE (flight/ace/ace.hpp)
  j["terrains"] = terrains;
  j["split"] = "by terrain: trial index % 5 == 0 of each class is validation";
  j["headings_deg"] = {0, 45, 90, 135, 180, 225, 270, 315};
  j["verdicts"] = {"safe",  "unknown_terrain", "geometry", "wheel_drop",
                   "bogie", "rocker",          "tilt",     "clearance"};
  return j;
}

struct Job {
  Trial trial;
  std::string name, run_dir, frames, out_file;
  bool run_ok = false;
  std::string error;
};

void label_job(Job& j, int maps) {
  try {
    rp::tools::DatasetTerrain t;
    t.name = j.name;
    t.cls = j.trial.cls;
    t.terrain = j.trial.terrain;
    t.seed = j.trial.seed;
    t.cfa = j.trial.cfa;
    t.slope_deg = j.trial.slope_deg;
    t.validation = j.trial.index % 5 == 0;
    rp::tools::replay_and_label(j.run_dir, j.frames, maps, j.trial.seed, t);
    const auto bytes = rp::tools::encode_terrain(t);
    rp::ground::write_atomically(j.out_file, std::string(bytes.begin(), bytes.end()));
    fs::remove(j.frames);  // about 40 MB a run; the labels are what is kept
  } catch (const std::exception& e) {
    j.error = e.what();
  }
}

int cmd_dataset(int argc, char** argv) {
  std::string path, out;
  double maps_arg = 8, jobs_arg = 2, limit_arg = 0;
  rp::tools::Cli cli("dataset",
                     "The learned heuristic's training set: baseline closed-loop runs on the "
                     "campaign's terrains, --maps heightmaps sampled per run, each labelled with "
                     "the flight's ACE verdict at every 0.2 m cell x 8 headings "
                     "(docs/learned.md). Resumes: terrains already written are skipped.");
  cli.app().add_option("campaign", path, "the campaign file (YAML)")->required()->type_name("FILE");
  cli.number("--maps", maps_arg, 1, 1000, "heightmaps sampled per terrain (paper: 8)", true);
  cli.number("--jobs", jobs_arg, 1, 64, "runs at a time", true);
  cli.number("--terrains", limit_arg, 0, 1e6, "stop after this many terrains (0: all)", true);
  cli.app().add_option("--out", out, "output folder")->type_name("DIR")->required();
  if (const int rc = cli.parse(argc, argv); rc >= 0) return rc;
  try {
    const rp::ground::Campaign c = rp::ground::load_campaign(path);
    const std::string campaign_text = file_text(path);
    const int maps = static_cast<int>(maps_arg), jobs = static_cast<int>(jobs_arg);
    const rp::ground::Variant* variant = nullptr;
    std::vector<Trial> trials = dataset_trials(c, &variant);
    if (limit_arg > 0 && trials.size() > limit_arg)
      trials.resize(static_cast<std::size_t>(limit_arg));
    fs::create_directories(out + "/terrains");
    fs::create_directories(out + "/runs");
    const auto want = manifest(c, campaign_text, maps, trials.size());
    if (fs::exists(out + "/dataset.json")) {
      auto have = nlohmann::ordered_json::parse(file_text(out + "/dataset.json"), nullptr, false);
      for (const char* k : {"version", "campaign_crc32", "maps_per_terrain", "ace_revision"})
        if (have.is_discarded() || have[k] != want[k])
          throw UsageError{out + "/dataset.json: made from another campaign, --maps or ACE " +
                           "revision (key '" + k + "'); use a new --out"};
    }
    rp::ground::write_atomically(out + "/dataset.json", want.dump(2) + "\n");
    std::vector<Job> todo;
    for (const Trial& t : trials) {
      Job j;
      j.trial = t;
      j.name = t.cls + "_" + std::to_string(t.index);
      j.run_dir = out + "/runs/" + j.name;
      j.frames = j.run_dir + "/frames.rpfr";
      j.out_file = out + "/terrains/" + j.name + ".rpds";
      if (!fs::exists(j.out_file)) todo.push_back(j);
    }
    std::fprintf(stderr, "dataset %s: %zu terrains, %zu to do, %d maps each, %d at a time\n",
                 c.name.c_str(), trials.size(), todo.size(), maps, jobs);
    int failed = 0;
    for (std::size_t at = 0; at < todo.size(); at += static_cast<std::size_t>(jobs)) {
      const std::size_t end = std::min(todo.size(), at + static_cast<std::size_t>(jobs));
      std::vector<rp::tools::PoolRun> runs;
      for (std::size_t i = at; i < end; ++i) {
        Job& j = todo[i];
        // A run killed mid-way leaves no summary: run it again.
        if (fs::exists(j.run_dir + "/summary.json") && fs::exists(j.frames)) continue;
        fs::create_directories(j.run_dir);
        rp::tools::PoolRun r;
        r.name = j.name;
        r.scenario = j.run_dir + "/scenario.yaml";
        r.out = j.run_dir;
        r.record_frames = j.frames;
        rp::ground::write_atomically(r.scenario, rp::tools::scenario_text(c, j.trial, *variant));
        runs.push_back(r);
      }
      rp::tools::run_all(runs, "native", jobs);
      std::vector<std::thread> threads;
      for (std::size_t i = at; i < end; ++i)
        threads.emplace_back(label_job, std::ref(todo[i]), maps);
      for (auto& t : threads) t.join();
      for (std::size_t i = at; i < end; ++i)
        if (!todo[i].error.empty()) {
          ++failed;
          std::fprintf(stderr, "dataset: %s: %s\n", todo[i].name.c_str(), todo[i].error.c_str());
        }
      std::fprintf(stderr, "dataset %s: %zu of %zu terrains done (%d failed)\n", c.name.c_str(),
                   trials.size() - todo.size() + end - failed, trials.size(), failed);
    }
    return failed > 0 ? rp::tools::kInfrastructure : rp::tools::kOk;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "roverpil dataset: %s\n", e.what.c_str());
    return rp::tools::kBadInput;
  } catch (const rp::ground::ScenarioError& e) {
    std::fprintf(stderr, "roverpil dataset: %s\n", e.what());
    return rp::tools::kBadInput;
  }
}

}  // namespace

RP_REGISTER_COMMAND("dataset",
                    "the learned heuristic's training set from baseline closed-loop runs",
                    cmd_dataset);
