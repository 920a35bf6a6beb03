#include "experiment/staging_dir.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <system_error>
#include <vector>

namespace armbench::experiment {

namespace fs = std::filesystem;

namespace {
fs::path make_temp_sibling(const fs::path& final_dir, const char* tag) {
  fs::path parent = final_dir.parent_path();
  if (parent.empty()) parent = ".";
  fs::create_directories(parent);
  std::string pattern = (parent / (final_dir.filename().string() + tag + "XXXXXX")).string();
  std::vector<char> buf(pattern.begin(), pattern.end());
  buf.push_back('\0');
  if (::mkdtemp(buf.data()) == nullptr) {
    throw std::runtime_error("cannot create a temporary directory beside " + final_dir.string() + ": " +
                             std::strerror(errno));
  }
  return fs::path(buf.data());
}
}  // namespace

StagingDir::StagingDir(fs::path final_dir) : final_(std::move(final_dir)) {
  if (final_.filename().empty()) final_ = final_.parent_path();  // "results/" -> "results"
  tmp_ = make_temp_sibling(final_, ".tmp-");
}

StagingDir::~StagingDir() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(tmp_, ec);
  }
}

void StagingDir::commit() {
  if (committed_) return;
  std::error_code ec;
  if (fs::exists(final_)) {
    // Move the old directory aside first: rename(2) cannot replace a non-empty directory.
    const fs::path old = make_temp_sibling(final_, ".old-");
    fs::remove(old);
    fs::rename(final_, old);
    fs::rename(tmp_, final_);
    fs::remove_all(old, ec);
  } else {
    fs::rename(tmp_, final_);
  }
  committed_ = true;
}

void write_file_atomically(const fs::path& file, const std::string& content) {
  const fs::path tmp = file.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
    out << content;
    if (!out) throw std::runtime_error("error writing " + tmp.string());
  }
  fs::rename(tmp, file);
}

}  // namespace armbench::experiment
