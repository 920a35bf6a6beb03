// Removal of live staging directories on SIGINT/SIGTERM/SIGHUP (staging_dir.hpp).
//
// The handler only writes the signal number to a pipe (async-signal-safe); a thread reading that
// pipe removes the registered directories with ordinary code, restores the default action and
// re-raises the signal, so the process still dies of it (exit status 128 + signal in a shell).
#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <set>
#include <system_error>
#include <thread>

#include "experiment/staging_dir.hpp"
#include "experiment/staging_registry.hpp"

namespace armbench::experiment {

namespace fs = std::filesystem;

namespace detail {

namespace {
std::set<fs::path>& live_dirs() {
  static std::set<fs::path> dirs;
  return dirs;
}
int g_signal_pipe[2] = {-1, -1};

void on_signal(int signo) {
  const unsigned char b = static_cast<unsigned char>(signo);
  [[maybe_unused]] const ssize_t n = ::write(g_signal_pipe[1], &b, 1);
}

void remove_live_dirs_and_die() {
  unsigned char signo = 0;
  while (::read(g_signal_pipe[0], &signo, 1) != 1) {}
  std::lock_guard<std::mutex> lock(staging_registry_mutex());  // held until the process is gone
  for (const fs::path& d : live_dirs()) {
    // Worker threads may still be creating files in it: retry a few times.
    for (int attempt = 0; attempt < 5; ++attempt) {
      std::error_code ec;
      fs::remove_all(d, ec);
      if (!ec && !fs::exists(d, ec)) break;
    }
  }
  ::signal(signo, SIG_DFL);
  ::raise(signo);
  ::_exit(128 + signo);  // not reached: the default action of these signals ends the process
}
}  // namespace

std::mutex& staging_registry_mutex() {
  static std::mutex m;
  return m;
}
void register_staging_dir(const fs::path& dir) { live_dirs().insert(dir); }
void unregister_staging_dir(const fs::path& dir) { live_dirs().erase(dir); }

}  // namespace detail

void install_staging_cleanup_on_signals() {
  if (detail::g_signal_pipe[0] >= 0) return;
  if (::pipe2(detail::g_signal_pipe, O_CLOEXEC) != 0) return;  // no cleanup, but nothing breaks
  struct sigaction sa {};
  sa.sa_handler = detail::on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  for (int s : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction old {};
    ::sigaction(s, nullptr, &old);
    if (old.sa_handler == SIG_IGN) continue;  // ignored by whoever started us (nohup, a shell's & job)
    ::sigaction(s, &sa, nullptr);
  }
  std::thread(detail::remove_live_dirs_and_die).detach();
}

}  // namespace armbench::experiment
