#pragma once
// Turns a numbered PNG frame sequence into an MP4 with the ffmpeg program, when it is installed.
//
// Inputs : frames directory holding frame_%05d.png, frame rate (frames per second), output path.
// Outputs: the MP4 (H.264, yuv420p, bit-exact flags), written to "<out>.tmp.mp4" then renamed.
// Errors : RenderError when ffmpeg cannot be started or exits non-zero (its stderr is left on
//          the terminal); ffmpeg_on_path() lets callers skip the video quietly when absent.
#include <filesystem>

namespace armbench::render {

bool ffmpeg_on_path();

void encode_mp4(const std::filesystem::path& frames_dir, double frame_rate, const std::filesystem::path& out);

}  // namespace armbench::render
