/// \file runner.cpp
#include "impact/plan/runner.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <mutex>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <thread>
#include <fstream>
#include <sstream>

namespace impact::plan {

namespace {

std::atomic<bool> g_interrupted{false};

extern "C" void on_signal(int) { g_interrupted = true; }

int open_out(const std::filesystem::path& p, bool append) {
  const int fd = ::open(p.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC | (append ? O_APPEND : O_TRUNC), 0644);
  if (fd < 0) throw std::runtime_error(p.string() + ": cannot be written: " + std::strerror(errno));
  return fd;
}

void write_all(int fd, const char* b, ssize_t n) {
  while (n > 0) {
    const ssize_t w = ::write(fd, b, static_cast<std::size_t>(n));
    if (w < 0) {
      if (errno == EINTR) continue;
      return;
    }
    b += w;
    n -= w;
  }
}

}  // namespace

void catch_interrupts() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

bool interrupted() noexcept { return g_interrupted; }
void interrupt() noexcept { g_interrupted = true; }

Exit run_local(const Launch& l) {
  if (l.argv.empty()) throw std::runtime_error("run_local: an empty command line");
  const bool one_file = l.err == l.out;
  const int out = open_out(l.out, false);
  const int err = one_file ? out : open_out(l.err, false);
  int pipe_fd[2] = {-1, -1};
  if (l.echo_err && ::pipe2(pipe_fd, O_CLOEXEC) != 0) throw std::runtime_error("pipe failed");
  // The solvers' OpenMP threads spin 1000 rounds before they sleep where
  // the user sets no wait policy (libgomp spins some 300,000): the paper
  // scene to 5e-4 s took 7.1 s alone on 2 cores (7.0 spinning, 7.3 passive)
  // and 13.5 s beside another job (18.0 spinning).
  static std::once_flag spin;  // runs may start from two threads
  std::call_once(spin, [] {
    if (!std::getenv("OMP_WAIT_POLICY") && !std::getenv("GOMP_SPINCOUNT")) ::setenv("GOMP_SPINCOUNT", "1000", 0);
  });
  std::fflush(nullptr);
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    ::setpgid(0, 0);
    ::dup2(out, 1);
    ::dup2(l.echo_err ? pipe_fd[1] : err, 2);
    std::vector<char*> a;
    for (const auto& s : l.argv) a.push_back(const_cast<char*>(s.c_str()));
    a.push_back(nullptr);
    ::execvp(a[0], a.data());
    std::fprintf(stderr, "cannot run %s: %s\n", a[0], std::strerror(errno));
    ::_exit(127);
  }
  ::setpgid(pid, pid);
  if (l.echo_err) ::close(pipe_fd[1]);
  Exit x;
  int status = 0;
  bool done = false;
  // Copies what the child wrote to its standard error; false when nothing
  // came within timeout_ms or the pipe has closed.
  const auto drain = [&](int timeout_ms) {
    if (!l.echo_err || pipe_fd[0] < 0) {
      if (timeout_ms > 0) std::this_thread::sleep_for(std::chrono::milliseconds(timeout_ms));
      return false;
    }
    pollfd p{pipe_fd[0], POLLIN, 0};
    if (::poll(&p, 1, timeout_ms) <= 0) return false;
    char b[4096];
    const ssize_t n = ::read(pipe_fd[0], b, sizeof b);
    if (n > 0) {
      write_all(err, b, n);
      write_all(2, b, n);
      return true;
    }
    if (n == 0 || errno != EINTR) {
      ::close(pipe_fd[0]);
      pipe_fd[0] = -1;
    }
    return false;
  };
  // The run's progress: the last time either output file grew.
  const auto written = [&] {
    struct stat so {}, se {};
    const long long a = ::fstat(out, &so) == 0 ? static_cast<long long>(so.st_size) : 0;
    const long long b = ::fstat(err, &se) == 0 ? static_cast<long long>(se.st_size) : 0;
    return a + (one_file ? 0 : b);
  };
  long long last_size = written();
  auto last_growth = t0;
  while (!done) {
    drain(100);
    if (::waitpid(pid, &status, WNOHANG) == pid) {
      done = true;
      break;
    }
    const auto now = std::chrono::steady_clock::now();
    const double el = std::chrono::duration<double>(now - t0).count();
    if (const long long sz = written(); sz != last_size) {
      last_size = sz;
      last_growth = now;
    }
    const bool stalled = std::chrono::duration<double>(now - last_growth).count() > l.stall_s;
    if (el > l.limit_s || stalled || g_interrupted) {
      x.killed = !g_interrupted;
      x.stalled = stalled && !g_interrupted;
      x.interrupted = g_interrupted;
      ::kill(-pid, SIGTERM);
      for (int k = 0; k < 50 && ::waitpid(pid, &status, WNOHANG) != pid; ++k)
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
      ::kill(-pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      break;
    }
  }
  while (drain(50)) {
  }
  if (pipe_fd[0] >= 0) ::close(pipe_fd[0]);
  x.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (done && WIFEXITED(status)) x.code = WEXITSTATUS(status);
  if (!one_file) ::close(err);
  ::close(out);
  return x;
}

Launcher::Kind launcher_kind(const std::string& name) {
  if (name == "local") return Launcher::Kind::local;
  if (name == "slurm") return Launcher::Kind::slurm;
  throw std::invalid_argument("--launcher " + name + ": expected local or slurm");
}

namespace {

/// A word for a bash command line, single-quoted.
std::string quoted(const std::string& w) {
  std::string o = "'";
  for (char c : w) o += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return o + "'";
}

std::string text_of(const std::filesystem::path& p) {
  std::ifstream f(p);
  std::ostringstream b;
  b << f.rdbuf();
  return b.str();
}

std::atomic<unsigned> g_jobs{0};

Exit run_slurm(const Launch& l, const Launcher& how) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::absolute(l.out).parent_path();
  const std::string stem = l.out.filename().string();
  const std::string name = "impact-" + std::to_string(::getpid()) + "-" + std::to_string(g_jobs++);
  const fs::path script = dir / (stem + ".sbatch");
  {
    std::ofstream f(script);
    f << "#!/bin/bash\n# " << name << "\nexec";
    for (const auto& a : l.argv) f << " " << quoted(a);
    f << "\n";
    if (!f) throw std::runtime_error(script.string() + ": cannot be written");
  }
  std::vector<std::string> argv{"sbatch",
                                "--parsable",
                                "--wait",
                                "--job-name=" + name,
                                "--output=" + fs::absolute(l.out).string(),
                                "--error=" + fs::absolute(l.err).string(),
                                "--chdir=" + fs::current_path().string(),
                                "--ntasks=" + std::to_string(how.tasks),
                                "--cpus-per-task=" + std::to_string(how.cpus_per_task)};
  argv.insert(argv.end(), how.extra.begin(), how.extra.end());
  argv.push_back(script.string());
  const fs::path sub_out = dir / (stem + ".sbatch.out"), sub_err = dir / (stem + ".sbatch.err");
  Launch submit{argv, sub_out, sub_err, false, l.limit_s};  // no stall limit: the job may be queued
  Exit x = run_local(submit);
  if (x.killed || x.interrupted) {
    Launch cancel{{"scancel", "--name=" + name}, dir / (stem + ".scancel.out"), dir / (stem + ".scancel.err")};
    (void)run_local(cancel);
    return x;
  }
  // sbatch --wait exits with the job's status; a refused submission leaves
  // no job id on its standard output and says why on its error.
  if (x.code != 0 && text_of(sub_out).find_first_of("0123456789") == std::string::npos) {
    std::string why = text_of(sub_err);
    while (!why.empty() && why.back() == '\n') why.pop_back();
    throw std::runtime_error("sbatch refused the job " + name + ": " + (why.empty() ? "no message" : why));
  }
  if (l.echo_err) std::fputs(text_of(l.err).c_str(), stderr);
  return x;
}

}  // namespace

Exit run(const Launch& l, const Launcher& how) {
  return how.kind == Launcher::Kind::slurm ? run_slurm(l, how) : run_local(l);
}

}  // namespace impact::plan
