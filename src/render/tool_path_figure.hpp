#pragma once
// square_paths.png: the desired tool path and the actual paths of the compared controllers (the
// paper's Fig. 10(b)), seen square-on to the plane of the desired path.
//
// Inputs : a case directory with timeseries_<controller>_c<cycle>.csv holding X/Y/Z tool columns
//          for at least one of options.path_controllers (the last recorded cycle of each is drawn),
//          RenderOptions (size, surface, deviation_magnification).
// Output : <out_dir>/square_paths.png: each actual path drawn as desired + magnification x
//          (measured - desired) on a 10 mm grid, a legend with each controller's cycle and its
//          largest deviation in mm, the magnification printed on the image.
// Errors : RenderError (no compared run, a run without tool columns, a bad magnification).
#include <filesystem>

#include "render/case_renderings.hpp"

namespace armbench::render {

/// Writes square_paths.png for the runs found in case_dir; returns the file written.
std::filesystem::path write_tool_path_figure(const std::filesystem::path& case_dir, const RenderOptions& options,
                                             const std::filesystem::path& out_dir);

}  // namespace armbench::render
