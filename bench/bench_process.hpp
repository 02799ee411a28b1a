// SPDX-License-Identifier: GPL-3.0-or-later
// A tool run timed as a child process, for the benchmarks that time whole pipelines: wall time,
// CPU time (the child and everything it waited for) and peak resident memory.
#pragma once
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <string>

namespace bench {

struct ProcessRun {
  double seconds = 0;  // wall
  double cpu = 0;      // user + system of the child and its waited-for descendants
  long max_rss_kb = 0;
  int status = -1;
};

// Runs `cmd` through /bin/sh and waits for it.
inline ProcessRun timed_process(const std::string& cmd) {
  ProcessRun r;
  const auto t0 = std::chrono::steady_clock::now();
  pid_t pid = fork();
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  struct rusage ru {};
  wait4(pid, &status, 0, &ru);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.cpu = ru.ru_utime.tv_sec + ru.ru_stime.tv_sec + 1e-6 * (ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
  r.max_rss_kb = ru.ru_maxrss;
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128;
  return r;
}

}  // namespace bench
