// roverpil train DATASET --out MODEL.rplh [--epochs N] [--seed S] [--max-terrains K]
//                [--stop-after E]
// Trains the learned heuristic on a `roverpil dataset` folder with PyTorch from Debian
// (tools/learn/train.py under /usr/bin/python3; docs/learned.md). Writes MODEL.rplh, MODEL.json
// and MODEL.golden; a rerun resumes from MODEL.ckpt. Exit codes are the script's: 0 trained,
// 2 bad input, 3 no Python/PyTorch or not finished (--stop-after: rerun to go on).
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <string>
#include <vector>

#include "tools/cli.hpp"
#include "tools/command.hpp"

namespace {

int cmd_train(int argc, char** argv) {
  std::string dataset, out;
  double epochs = 30, seed = 1, max_terrains = 0, ace_revision = 0, stop_after = 0;
  rp::tools::Cli cli("train",
                     "Trains the learned heuristic's U-Net on a roverpil dataset folder "
                     "(PyTorch, /usr/bin/python3); writes the flight's weight file MODEL, its "
                     "metadata MODEL.json (validation accuracy, recall, precision, F1, AUC, the "
                     "per-epoch curve) and the golden file MODEL.golden (docs/learned.md).");
  cli.app().add_option("dataset", dataset, "the dataset folder")->required()->type_name("DIR");
  cli.app().add_option("--out", out, "the model file to write")->required()->type_name("MODEL");
  cli.number("--epochs", epochs, 1, 10000, "passes over the training split", true);
  cli.number("--seed", seed, 0, 2147483647, "seeds the weights and the batch order", true);
  cli.number("--max-terrains", max_terrains, 0, 1e7, "use only the first K terrains (0: all)",
             true);
  cli.number("--ace-revision", ace_revision, 0, 65535,
             "the ACE revision of a dataset whose dataset.json does not record it (0: take "
             "dataset.json's)",
             true);
  cli.number("--stop-after", stop_after, 0, 10000,
             "stop after E epochs of this run and keep the checkpoint MODEL.ckpt, exit 3; "
             "the same command again goes on from it (0: train to the end)",
             true);
  if (const int rc = cli.parse(argc, argv); rc >= 0) return rc;
  const std::string script = ROVERPIL_LEARN_DIR "/train.py";
  if (access("/usr/bin/python3", X_OK) != 0) {
    std::fprintf(stderr, "roverpil train: /usr/bin/python3 is missing (./roverpil setup)\n");
    return rp::tools::kInfrastructure;
  }
  std::string command = "roverpil train";
  for (int i = 1; i < argc; ++i) command += std::string(" ") + argv[i];
  std::vector<std::string> args = {"/usr/bin/python3",
                                   script,
                                   dataset,
                                   "--out",
                                   out,
                                   "--epochs",
                                   std::to_string(static_cast<long>(epochs)),
                                   "--seed",
                                   std::to_string(static_cast<long>(seed)),
                                   "--max-terrains",
                                   std::to_string(static_cast<long>(max_terrains)),
                                   "--stop-after",
                                   std::to_string(static_cast<long>(stop_after)),
                                   "--command",
                                   command};
  if (ace_revision > 0)
    args.insert(args.end() - 2,
                {"--ace-revision", std::to_string(static_cast<long>(ace_revision))});
  std::vector<char*> cargs;
  for (auto& a : args) cargs.push_back(a.data());
  cargs.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) return rp::tools::kInfrastructure;
  if (pid == 0) {
    execv(cargs[0], cargs.data());
    _exit(127);
  }
  int status = 0;
  if (waitpid(pid, &status, 0) != pid || !WIFEXITED(status)) return rp::tools::kInfrastructure;
  const int rc = WEXITSTATUS(status);
  if (rc == 1 || rc == 127) {  // a Python traceback or no interpreter: not the user's input
    std::fprintf(stderr, "roverpil train: %s failed (exit %d)\n", script.c_str(), rc);
    return rp::tools::kInfrastructure;
  }
  return rc;
}

}  // namespace

RP_REGISTER_COMMAND("train", "train the learned heuristic on a dataset (PyTorch)", cmd_train);
