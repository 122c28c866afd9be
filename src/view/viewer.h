// run_viewer: relievo-view's job. Loads INPUT (load_scene), opens the window, and either runs the
// interactive loop or, in automated runs (--frames / --screenshot), renders the frames, writes the
// screenshot (PNG, atomic) and the frame-time JSON beside it, and returns.
//
// Keys: 1–5 modes, S side by side, Tab panel, R regenerate, P paint, L freeze the light, C reset camera,
// Esc quit; in line art I the LIC image, B boundaries and seeds, U undo, W write segments.json. Mouse: the
// light follows the cursor; left drag orbits (paints when painting is on; Shift erases, Ctrl smooths),
// right drag orbits, the wheel zooms; in line art a click places the region's backbone seed (Shift: adds a
// key-rib seed, Ctrl: removes one) and a drag cuts a region in two (LineartEditor).
#pragma once

#include "view/view_options.h"

namespace relievo::view {

/// @throws relievo::Error: InputError for unusable input (or a mode the input cannot show), GlError for
///         GL/GLFW failures, IoError when an output cannot be written.
void run_viewer(const ViewOptions& options);

}  // namespace relievo::view
