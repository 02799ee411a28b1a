// SPDX-License-Identifier: GPL-3.0-or-later
// Runs a real executable for tool tests: exit code, stdout and stderr captured.
#pragma once
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <thread>
#include <vector>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace mumodel_test {

// Under AddressSanitizer (GCC and Clang define these with -fsanitize=address; `make test-asan`)
// code runs several times slower: the longest tests run a smaller case there, with the same
// assertions.
#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kSanitized = true;
#else
inline constexpr bool kSanitized = false;
#endif
#else
inline constexpr bool kSanitized = false;
#endif

// MUMODEL_NEEDS(cond, why): a test that cannot run without an optional part (fe-solve-mpi, gmsh,
// a tool). With MUMODEL_REQUIRE_ALL_DEPS, CMake's default and CI's build, the part's absence
// fails the test, so that a build lacking it cannot pass for one that ran it; configured with
// -DMUMODEL_REQUIRE_ALL_DEPS=OFF the test reports as skipped, with the reason. (The if/else form
// keeps a following `else` of the caller's from binding here.)
#if MUMODEL_REQUIRE_ALL_DEPS
#define MUMODEL_NEEDS(cond, why) \
  if (cond) {                    \
  } else                         \
    FAIL() << why << " (the build requires it: MUMODEL_REQUIRE_ALL_DEPS is ON)"
#else
#define MUMODEL_NEEDS(cond, why) \
  if (cond) {                    \
  } else                         \
    GTEST_SKIP() << why
#endif

struct RunResult {
  int code = -1;
  std::string out, err;
  // Number of lines on stderr (a one-line error message has exactly 1).
  int err_lines() const {
    int n = 0;
    for (char c : err) n += (c == '\n');
    return n;
  }
};

inline std::string bin(const std::string& tool) { return std::string(MUMODEL_BIN) + "/" + tool; }

inline std::string slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// A fresh scratch folder per test, removed unless MUMODEL_KEEP_TMP is set.
struct TempDir {
  std::filesystem::path path;
  explicit TempDir(const std::string& tag) {
    std::string tmpl = (std::filesystem::temp_directory_path() / ("mumodel-" + tag + "-XXXXXX")).string();
    char* p = mkdtemp(tmpl.data());
    path = p ? p : tmpl;
  }
  ~TempDir() {
    if (!std::getenv("MUMODEL_KEEP_TMP")) {
      std::error_code ec;
      std::filesystem::remove_all(path, ec);
    }
  }
  std::string operator/(const std::string& name) const { return (path / name).string(); }
};

// Runs `cmd` through /bin/sh; stdout and stderr go to files in a scratch folder.
inline RunResult run(const std::string& cmd) {
  TempDir io("run");
  std::string o = io / "stdout", e = io / "stderr";
  std::string full = cmd + " >" + o + " 2>" + e;
  int status = std::system(full.c_str());
  RunResult r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = slurp(o);
  r.err = slurp(e);
  return r;
}

inline bool exists(const std::string& p) { return std::filesystem::exists(p); }

// Temporaries of output `out` in its folder, by the documented names (docs/artefacts.md): the
// writers' .<name>.tmp.XXXXXX and the <name>.tmp of earlier versions.
inline std::vector<std::string> temporaries_of(const std::string& out) {
  namespace fs = std::filesystem;
  const fs::path p(out);
  const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
  const std::string name = p.filename().string();
  std::vector<std::string> v;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string f = e.path().filename().string();
    if (f.rfind("." + name + ".tmp.", 0) == 0 || f == name + ".tmp") v.push_back(e.path().string());
  }
  return v;
}

// Every temporary below `dir`: any name containing ".tmp".
inline std::vector<std::string> temporaries_below(const std::string& dir) {
  std::vector<std::string> v;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    if (e.path().filename().string().find(".tmp") != std::string::npos) v.push_back(e.path().string());
  return v;
}

// Starts a tool without a shell (so a signal sent to the pid reaches the tool itself);
// stdout and stderr go to /dev/null.
inline pid_t spawn(const std::vector<std::string>& args) {
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    if (!freopen("/dev/null", "w", stdout) || !freopen("/dev/null", "w", stderr)) _exit(126);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

namespace detail {
inline std::map<pid_t, int>& reaped() {
  static std::map<pid_t, int> m;
  return m;
}
inline int exit_code(int status) { return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status); }
}  // namespace detail

// Waits (up to `timeout_s`) until `path` exists; false when the process ended first.
inline bool wait_for_file(pid_t pid, const std::string& path, double timeout_s = 60) {
  auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < end) {
    if (exists(path)) return true;
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) {
      detail::reaped()[pid] = detail::exit_code(status);
      return exists(path);
    }
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
  return false;
}

// Exit code of a spawned process (128 + signal when killed).
inline int wait_exit(pid_t pid) {
  auto it = detail::reaped().find(pid);
  if (it != detail::reaped().end()) return it->second;
  int status = 0;
  if (waitpid(pid, &status, 0) != pid) return -1;
  return detail::exit_code(status);
}

}  // namespace mumodel_test
