// SPDX-License-Identifier: GPL-3.0-or-later
// The hand-over decision of fe-solve under mpirun (see the header); only the config's `parallel`
// section is read, by its own reader: the tool that runs reads and checks it in full.
#include "mumodel/mechanics/mpi_handover.hpp"

#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <iostream>

#include "mumodel/mechanics/parallel_options.hpp"

namespace mumodel::mechanics {

int launched_ranks() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE"})
    if (const char* s = std::getenv(v)) return std::max(1, std::atoi(s));
  return std::getenv("PMIX_RANK") ? 1 : 0;
}

bool needs_mpi_build(int argc, char** argv) {
  const int ranks = launched_ranks();
  if (ranks != 1) return ranks > 1;
  std::string path;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    // Every form the tool's parser takes: -c FILE, -cFILE, --config FILE, --config=FILE.
    if ((a == "-c" || a == "--config") && i + 1 < argc)
      path = argv[i + 1];
    else if (a.rfind("--config=", 0) == 0)
      path = a.substr(9);
    else if (a.size() > 2 && a.rfind("-c", 0) == 0)
      path = a.substr(2);
  }
  if (path.empty()) return false;
  // An unreadable or invalid config stays here: this build reports what is wrong, as the MPI
  // build would, and says so even where the MPI build is missing.
  const auto par = peek_parallel(path);
  return par && par->solver != ParallelSolver::direct;
}

namespace {

volatile sig_atomic_t g_child = 0;

void forward(int sig) {
  if (g_child > 0) kill(static_cast<pid_t>(g_child), sig);
}

}  // namespace

int run_supervised(const std::string& exe, char** argv, const std::string& tool) {
  const pid_t parent = getpid();
  // Signals that arrive between fork and the handlers being set are held, not lost.
  sigset_t block, old;
  sigemptyset(&block);
  for (int s : {SIGTERM, SIGINT, SIGHUP, SIGQUIT}) sigaddset(&block, s);
  sigprocmask(SIG_BLOCK, &block, &old);
  const pid_t child = fork();
  if (child < 0) {
    std::cerr << tool << ": error: cannot start " << exe << ": " << std::strerror(errno) << "\n";
    return 1;
  }
  if (child == 0) {
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(1);  // the supervisor died before prctl took effect
    sigprocmask(SIG_SETMASK, &old, nullptr);
    execv(exe.c_str(), argv);
    std::cerr << tool << ": error: started by mpirun, but " << exe << " (" << tool
              << "'s MPI build) cannot be run: build with PETSc installed (make deps)\n";
    _exit(2);
  }
  g_child = child;
  struct sigaction sa {};
  sa.sa_handler = forward;
  sigemptyset(&sa.sa_mask);
  for (int s : {SIGTERM, SIGINT, SIGHUP, SIGQUIT}) sigaction(s, &sa, nullptr);
  sigprocmask(SIG_SETMASK, &old, nullptr);
  int status = 0;
  while (waitpid(child, &status, 0) < 0)
    if (errno != EINTR) return 1;
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  const int sig = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  std::cerr << tool << ": error: the rank's process " << child << " was ended by signal " << sig << " ("
            << strsignal(sig) << "); the run is abandoned, no result is written\n";
  return 1;
}

}  // namespace mumodel::mechanics
