#include "render/video_encoder.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "render/render_error.hpp"

extern char** environ;

namespace armbench::render {

bool ffmpeg_on_path() {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return false;
  std::stringstream dirs(path);
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) continue;
    const std::string candidate = dir + "/ffmpeg";
    if (::access(candidate.c_str(), X_OK) == 0) return true;
  }
  return false;
}

void encode_mp4(const std::filesystem::path& frames_dir, double frame_rate, const std::filesystem::path& out) {
  if (!(frame_rate > 0.0)) throw RenderError("encode_mp4: frame rate must be positive");
  std::filesystem::path tmp = out;
  tmp += ".tmp.mp4";
  char rate[32];
  std::snprintf(rate, sizeof rate, "%.6g", frame_rate);
  const std::string pattern = (frames_dir / "frame_%05d.png").string();
  std::vector<std::string> args = {
      "ffmpeg", "-nostdin", "-hide_banner", "-loglevel", "error", "-y", "-framerate", rate, "-i", pattern,
      // H.264 needs even dimensions.
      "-vf", "scale=trunc(iw/2)*2:trunc(ih/2)*2", "-c:v", "libx264", "-pix_fmt", "yuv420p", "-threads", "1", "-fflags",
      "+bitexact", "-flags:v", "+bitexact", "-map_metadata", "-1", tmp.string()};
  std::vector<char*> argv;
  argv.reserve(args.size() + 1);
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = ::posix_spawnp(&pid, "ffmpeg", nullptr, nullptr, argv.data(), environ);
  if (rc != 0) throw RenderError(std::string("cannot start ffmpeg: ") + std::strerror(rc));
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw RenderError(std::string("waiting for ffmpeg failed: ") + std::strerror(errno));
  }
  std::error_code ec;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::filesystem::remove(tmp, ec);
    throw RenderError("ffmpeg failed (exit status " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) +
                      ") encoding " + pattern + " into " + out.string());
  }
  std::filesystem::rename(tmp, out, ec);
  if (ec) throw RenderError("cannot move the video to " + out.string() + ": " + ec.message());
}

}  // namespace armbench::render
