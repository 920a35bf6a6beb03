#pragma once
// The pictures `armbench run` and `armbench reproduce` draw after a case's numbers are written.
//
// Inputs : the case YAML (for its URDF) and the case's results directory.
// Output : the stills, frames and video of render::write_case_renderings in that directory, for
//          sfrbfnc when it ran, else the first controller present: all of them or none (they are
//          drawn into case_dir/.pictures.partial and moved beside the numbers when complete). A
//          failure is printed as "armbench: error: rendering <what> failed (numbers kept, no
//          pictures): ..." and returned as kExitRenderFailed (the numbers stay, no partial picture
//          is left). In a build without the renderer: nothing, 0.
//          With `progress`, one line per phase on stderr ("[case1] render frames: 58/114 PNG (50 %), 0.8 s").
#include <filesystem>
#include <string>

namespace armbench::app {

int render_case_pictures(const std::filesystem::path& case_yaml, const std::filesystem::path& case_dir,
                         const std::string& what, bool progress);

}  // namespace armbench::app
