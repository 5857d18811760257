#include "tools/campaign/slurm.hpp"

#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "ground/ops/run_files.hpp"
#include "tools/command.hpp"

namespace rp::tools::campaign {

namespace fs = std::filesystem;

namespace {

std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// Runs a shell command line and returns its stdout; rc gets its exit status.
std::string capture(const std::string& command, int& rc) {
  std::string out;
  FILE* p = popen(command.c_str(), "r");
  if (!p) {
    rc = -1;
    return out;
  }
  char buf[512];
  while (std::fgets(buf, sizeof buf, p)) out += buf;
  const int status = pclose(p);
  rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return out;
}

}  // namespace

std::string active_slurm_jobs(const std::string& out_dir) {
  std::ifstream f(fs::path(out_dir) / "slurm" / "jobs.txt");
  std::string line, last;
  while (std::getline(f, line))
    if (!line.empty()) last = line;
  std::istringstream words(last);
  std::string submission, ids, id;
  words >> submission;
  while (words >> id) ids += (ids.empty() ? "" : ",") + id;
  if (ids.empty()) return "";
  int rc = 0;  // squeue exits 1 for ids the controller has already forgotten: none active
  const std::string active =
      capture("squeue -h -o %i -t PENDING,RUNNING,SUSPENDED,CONFIGURING,COMPLETING -j " + ids +
                  " 2>/dev/null",
              rc);
  return active.empty() ? "" : ids;
}

namespace {

// The array task script: task i runs the trials on line i + 1 of tasks.txt, one after the other,
// and records each one's exit code atomically, as the local pool does.
std::string task_script(const SlurmOptions& o, const fs::path& out, const fs::path& sub) {
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# roverpil campaign " << o.name << ": array task $SLURM_ARRAY_TASK_ID runs the trials\n"
    << "# on line $SLURM_ARRAY_TASK_ID + 1 of tasks.txt (written by roverpil campaign --slurm).\n"
    << "set -u\ncd " << quoted(out.string()) << " || exit 3\n"
    << "worst=0\n"
    << "for name in $(sed -n \"$((SLURM_ARRAY_TASK_ID + 1))p\" "
    << quoted((sub / "tasks.txt").string()) << "); do\n"
    << "  rm -f \"trials/$name/exit_code\"\n"
    << "  " << quoted(self_executable())
    << " run \"trials/$name.yaml\" --out \"trials/$name\" --quiet >/dev/null\n"
    << "  rc=$?\n"
    << "  mkdir -p \"trials/$name\" && echo $rc > \"trials/$name/exit_code.partial\" &&\n"
    << "    mv -f \"trials/$name/exit_code.partial\" \"trials/$name/exit_code\"\n"
    << "  if [ $rc -gt 1 ] && [ $rc -gt $worst ]; then worst=$rc; fi\n"
    << "done\nexit $worst\n";
  return s.str();
}

std::string collect_script(const SlurmOptions& o, const fs::path& out) {
  return "#!/bin/bash\n# roverpil campaign " + o.name +
         ": aggregates the trials once the array ended.\n" + "exec " + quoted(self_executable()) +
         " campaign " + quoted(fs::absolute(o.campaign_file).string()) + " --out " +
         quoted(out.string()) + " --collect\n";
}

int job_id(const std::string& parsable) {
  try {
    return std::stoi(parsable);  // "123" or "123;cluster"
  } catch (...) {
    return -1;
  }
}

// A fresh OUT/slurm/submit-N folder for one submission (N = 1, 2, ...).
fs::path new_submission(const fs::path& out) {
  const fs::path slurm_dir = out / "slurm";
  fs::create_directories(slurm_dir);
  int k = 1;
  while (fs::exists(slurm_dir / ("submit-" + std::to_string(k)))) ++k;
  const fs::path sub = slurm_dir / ("submit-" + std::to_string(k));
  fs::create_directories(sub);
  return sub;
}

// The sbatch line that submits OUT/slurm/submit-N/array.sh as an array of `tasks` tasks, each
// writing task-I.out beside it; `wait` blocks until every task has ended.
std::string array_command(const SlurmOptions& o, const fs::path& sub, std::size_t tasks,
                          bool wait) {
  const std::string partition = o.partition.empty() ? "" : " --partition=" + quoted(o.partition);
  return std::string("sbatch") + (wait ? " --wait" : "") +
         " --parsable --job-name=" + quoted("rp-" + o.name) + partition +
         " --cpus-per-task=" + std::to_string(o.cpus_per_task) + " --array=0-" +
         std::to_string(tasks - 1) + " --output=" + quoted((sub / "task-%a.out").string()) + " " +
         quoted((sub / "array.sh").string());
}

int sbatch_missing(const char* who) {
  std::fprintf(stderr,
               "roverpil %s: sbatch not found: run on a Slurm submit host (Debian slurm-client; "
               "docs/slurm.md)\n",
               who);
  return kInfrastructure;
}

}  // namespace

int submit_to_slurm(const SlurmOptions& o, const std::vector<std::string>& names) {
  const fs::path out = fs::absolute(o.out_dir).lexically_normal();
  const fs::path slurm_dir = out / "slurm";
  const fs::path sub = new_submission(out);
  const std::string submission = sub.filename().string();
  const std::size_t n = names.size();
  const std::size_t chunk = o.chunk > 0 ? o.chunk : (n + 999) / 1000;
  std::string tasks;
  std::size_t task_count = 0;
  for (std::size_t i = 0; i < n; i += chunk, ++task_count) {
    for (std::size_t j = i; j < std::min(n, i + chunk); ++j) tasks += (j > i ? " " : "") + names[j];
    tasks += "\n";
  }
  ground::write_atomically((sub / "tasks.txt").string(), tasks);
  ground::write_atomically((sub / "array.sh").string(), task_script(o, out, sub));
  ground::write_atomically((sub / "collect.sh").string(), collect_script(o, out));
  const std::string partition = o.partition.empty() ? "" : " --partition=" + quoted(o.partition);
  int rc = 0;
  const std::string array_out = capture(array_command(o, sub, task_count, false), rc);
  const int array = job_id(array_out);
  if (rc == 127) return sbatch_missing("campaign");
  if (rc != 0 || array < 0) {
    std::fprintf(stderr, "roverpil campaign: sbatch refused the array (exit %d): %s\n", rc,
                 array_out.c_str());
    return kInfrastructure;
  }
  const std::string collect_out =
      capture("sbatch --parsable --job-name=" + quoted("rp-" + o.name + "-collect") + partition +
                  " --dependency=afterany:" + std::to_string(array) +
                  " --output=" + quoted((sub / "collect.out").string()) + " " +
                  quoted((sub / "collect.sh").string()),
              rc);
  const int collect = job_id(collect_out);
  std::ofstream(slurm_dir / "jobs.txt", std::ios::app)
      << submission << ' ' << array << (collect >= 0 ? " " + std::to_string(collect) : "") << '\n';
  if (rc != 0 || collect < 0) {
    std::fprintf(stderr,
                 "roverpil campaign: array %d submitted, but sbatch refused the collect job (exit "
                 "%d): %s; run roverpil campaign %s --out %s --collect once it ends\n",
                 array, rc, collect_out.c_str(), o.campaign_file.c_str(), out.c_str());
    return kInfrastructure;
  }
  std::printf(
      "campaign %s: %zu trials as job array %d (%zu tasks of up to %zu), collect job %d; "
      "squeue -j %d,%d to watch; results in %s/campaign.json\n",
      o.name.c_str(), n, array, task_count, chunk, collect, array, collect, out.c_str());
  return kOk;
}

namespace {

// The array task script of run_and_wait_on_slurm: task i runs runs[i], its arguments written out
// quoted, and records the exit code atomically in the run's folder.
std::string wait_script(const std::vector<PoolRun>& runs, const std::string& flight,
                        const std::string& name) {
  std::ostringstream s;
  s << "#!/bin/bash\n# roverpil " << name
    << ": array task $SLURM_ARRAY_TASK_ID runs the run of that index (written by roverpil).\n"
    << "set -u\ncase \"$SLURM_ARRAY_TASK_ID\" in\n";
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const PoolRun& r = runs[i];
    s << "  " << i << ") out=" << quoted(fs::absolute(r.out).string()) << "; set -- "
      << quoted(fs::absolute(r.scenario).string()) << " --out \"$out\" --quiet";
    if (!flight.empty()) s << " --flight " << quoted(flight);
    for (const std::string& a : r.args) s << ' ' << quoted(a);
    s << " ;;\n";
  }
  s << "  *) exit 3 ;;\nesac\n"
    << "rm -f \"$out/exit_code\"\n"
    << quoted(self_executable()) << " run \"$@\" >/dev/null\n"
    << "rc=$?\n"
    << "mkdir -p \"$out\" && echo $rc > \"$out/exit_code.partial\" &&\n"
    << "  mv -f \"$out/exit_code.partial\" \"$out/exit_code\"\n"
    << "if [ $rc -gt 1 ]; then exit $rc; fi\n";
  return s.str();
}

}  // namespace

int run_and_wait_on_slurm(std::vector<PoolRun>& runs, const std::string& flight,
                          const SlurmOptions& o) {
  if (runs.empty()) return kOk;
  const fs::path sub = new_submission(fs::absolute(o.out_dir).lexically_normal());
  ground::write_atomically((sub / "array.sh").string(), wait_script(runs, flight, o.name));
  int rc = 0;
  // --wait returns when every task has ended; its status is the array's worst, which the runs'
  // own exit codes below say better.
  const std::string array_out = capture(array_command(o, sub, runs.size(), true), rc);
  if (rc == 127) return sbatch_missing("budget");
  if (job_id(array_out) < 0) {
    std::fprintf(stderr, "roverpil budget: sbatch refused the array (exit %d): %s\n", rc,
                 array_out.c_str());
    return kInfrastructure;
  }
  for (PoolRun& r : runs) {
    std::ifstream code(fs::path(r.out) / "exit_code");
    if (!(code >> r.exit_code)) r.exit_code = kInfrastructure;  // the task died before writing it
    std::ifstream f(fs::path(r.out) / "summary.json");
    r.summary = nlohmann::json::parse(f, nullptr, false);
  }
  return kOk;
}

}  // namespace rp::tools::campaign
