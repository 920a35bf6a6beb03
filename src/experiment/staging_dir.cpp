#include "experiment/staging_dir.hpp"

#include <fcntl.h>
#include <signal.h>
#include <stdio.h>  // renameat2 (glibc >= 2.28)
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <system_error>
#include <vector>

#include "experiment/staging_registry.hpp"

namespace armbench::experiment {

namespace fs = std::filesystem;

namespace {

std::string staging_prefix(const fs::path& final_dir) { return final_dir.filename().string() + ".tmp-"; }

fs::path parent_of(const fs::path& final_dir) {
  fs::path parent = final_dir.parent_path();
  return parent.empty() ? fs::path(".") : parent;
}

fs::path make_staging_sibling(const fs::path& final_dir) {
  const fs::path parent = parent_of(final_dir);
  fs::create_directories(parent);
  const std::string pattern = (parent / (staging_prefix(final_dir) + std::to_string(::getpid()) + "-XXXXXX")).string();
  std::vector<char> buf(pattern.begin(), pattern.end());
  buf.push_back('\0');
  if (::mkdtemp(buf.data()) == nullptr) {
    throw std::runtime_error("cannot create a temporary directory beside " + final_dir.string() + ": " +
                             std::strerror(errno));
  }
  return fs::path(buf.data());
}

/// The owner pid in "<name>.tmp-<pid>-XXXXXX", or -1 when `entry` is not one of ours.
long owner_pid(const std::string& entry, const std::string& prefix) {
  if (entry.compare(0, prefix.size(), prefix) != 0) return -1;
  const char* digits = entry.c_str() + prefix.size();
  char* end = nullptr;
  const long pid = std::strtol(digits, &end, 10);
  if (end == digits || *end != '-' || std::strlen(end + 1) != 6 || pid <= 0) return -1;
  return pid;
}

bool process_alive(long pid) { return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM; }

/// True when nobody holds the directory's lock (its owner is gone or never took it).
bool lock_is_free(const fs::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return false;
  const bool free = ::flock(fd, LOCK_EX | LOCK_NB) == 0;
  ::close(fd);
  return free;
}

/// One rename: swaps `from` and `to` (both exist afterwards, contents exchanged).
bool exchange(const fs::path& from, const fs::path& to) {
  return ::renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), RENAME_EXCHANGE) == 0;
}

}  // namespace

int remove_stale_staging_dirs(const fs::path& final_dir) {
  std::error_code ec;
  const std::string prefix = staging_prefix(final_dir);
  int removed = 0;
  for (const fs::directory_entry& e : fs::directory_iterator(parent_of(final_dir), ec)) {
    const long pid = owner_pid(e.path().filename().string(), prefix);
    if (pid < 0 || !e.is_directory(ec) || e.is_symlink(ec)) continue;
    if (process_alive(pid) || !lock_is_free(e.path())) continue;
    fs::remove_all(e.path(), ec);
    if (!ec) ++removed;
  }
  return removed;
}

StagingDir::StagingDir(fs::path final_dir) : final_(std::move(final_dir)) {
  if (final_.filename().empty()) final_ = final_.parent_path();  // "results/" -> "results"
  remove_stale_staging_dirs(final_);
  std::lock_guard<std::mutex> lock(detail::staging_registry_mutex());
  tmp_ = make_staging_sibling(final_);
  lock_fd_ = ::open(tmp_.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (lock_fd_ >= 0) ::flock(lock_fd_, LOCK_EX);  // released by the kernel when this process dies
  detail::register_staging_dir(tmp_);
}

StagingDir::~StagingDir() {
  std::lock_guard<std::mutex> lock(detail::staging_registry_mutex());
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(tmp_, ec);
    detail::unregister_staging_dir(tmp_);
  }
  if (lock_fd_ >= 0) ::close(lock_fd_);
}

void StagingDir::commit() {
  if (committed_) return;
  std::lock_guard<std::mutex> lock(detail::staging_registry_mutex());
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(final_, ec);
  if (fs::is_directory(st) && !fs::is_empty(final_, ec)) {
    if (!exchange(tmp_, final_)) {
      throw std::runtime_error("cannot replace " + final_.string() + " by " + tmp_.string() + ": " +
                               std::strerror(errno) + " (the previous contents are unchanged)");
    }
    fs::remove_all(tmp_, ec);  // now the previous tree; if this fails the next run removes it
  } else {
    fs::rename(tmp_, final_);  // replaces an empty directory; throws (nothing changed) otherwise
  }
  detail::unregister_staging_dir(tmp_);
  committed_ = true;
}

void write_file_atomically(const fs::path& file, const std::string& content) {
  const fs::path tmp = file.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
    out << content;
    out.close();
    if (!out) {
      std::error_code ec;
      fs::remove(tmp, ec);
      throw std::runtime_error("error writing " + tmp.string() + " (disk full?)");
    }
  }
  fs::rename(tmp, file);
}

}  // namespace armbench::experiment
