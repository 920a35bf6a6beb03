#pragma once
// Burns the stills' and frames' short caption (case, controller, cycle, time) into an Image with a
// built-in 5x7 pixel font, so pictures explain themselves without a font library. Figures to be
// read as plots are drawn by scripts/plot (matplotlib), never with this font.
//
// Inputs : text (upper- and lower-case letters render as capitals; digits; space . , - + : = ( ) / % _ ' #),
//          top-left pixel position, integer scale, colour.
// Outputs: the pixels of the image; unknown characters draw as a hollow box.
#include <string_view>

#include "render/image.hpp"

namespace armbench::render {

/// Draws `text`; returns the x just after the last character.
int draw_text(Image& image, int x, int y, std::string_view text, int scale, Rgb colour);

/// Width in pixels of `text` drawn at `scale`.
int text_width(std::string_view text, int scale);

/// The text scale of captions and legends: one font pixel per 240 image rows (at least 1).
int caption_scale(const Image& image);
/// Text on a white box, so it stays legible over lines and the robot.
void draw_label(Image& image, int x, int y, std::string_view text, int scale, Rgb colour);
/// A caption in the image's top-left corner at caption_scale, in `colour`.
void draw_caption(Image& image, std::string_view text, Rgb colour);

}  // namespace armbench::render
