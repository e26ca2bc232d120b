#pragma once
// Running a tool as a user does (no shell): its exit status, its stdout and stderr, how long it
// took; a wall-clock limit kills it (SIGKILL) and says so.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace sky::test {

struct RunResult {
  int exit_code = -1;   // -1 when killed by a signal
  int signal = 0;       // the signal that ended it, 0 if it exited
  bool timed_out = false;
  double seconds = 0;
  std::string out, err;
};

inline std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A fresh directory under the system's temporary directory, removed with the object.
class TempDir {
 public:
  explicit TempDir(const std::string& tag) {
    path_ = std::filesystem::temp_directory_path() /
            ("sky-" + tag + "-" + std::to_string(::getpid()) + "-" + std::to_string(std::random_device{}()));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string operator/(const std::string& name) const { return (path_ / name).string(); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// Starts `argv` in `cwd` with stdout and stderr into files there; returns the pid (or -1).
inline pid_t spawnTool(const std::vector<std::string>& argv, const std::string& cwd, const std::string& tag) {
  std::vector<char*> a;
  for (const std::string& s : argv) a.push_back(const_cast<char*>(s.c_str()));
  a.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  const std::string out = cwd + "/." + tag + ".stdout", err = cwd + "/." + tag + ".stderr";
  posix_spawn_file_actions_addopen(&fa, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&fa, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addchdir_np(&fa, cwd.c_str());  // glibc >= 2.29
  pid_t pid = -1;
  if (posix_spawn(&pid, a[0], &fa, nullptr, a.data(), environ) != 0) pid = -1;
  posix_spawn_file_actions_destroy(&fa);
  return pid;
}

inline RunResult runTool(const std::vector<std::string>& argv, const std::string& cwd, double timeout_s = 120) {
  RunResult r;
  const std::string tag = "run";
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = spawnTool(argv, cwd, tag);
  if (pid < 0) {
    r.err = "cannot start " + argv[0];
    return r;
  }
  int status = 0;
  for (;;) {
    const pid_t w = ::waitpid(pid, &status, WNOHANG);
    if (w == pid) break;
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (s > timeout_s) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      r.timed_out = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  r.out = readAll(cwd + "/." + tag + ".stdout");
  r.err = readAll(cwd + "/." + tag + ".stderr");
  std::filesystem::remove(cwd + "/." + tag + ".stdout");
  std::filesystem::remove(cwd + "/." + tag + ".stderr");
  return r;
}

// A tool's path: the environment variable `env` if set (to run the same cases against another
// build), else the one this test was built with.
inline std::string toolPath(const char* env, const char* built) {
  const char* e = std::getenv(env);
  return e && *e ? e : built;
}

}  // namespace sky::test
