#pragma once
// RequireDisplay: `drive` opens a window; before it does, check there is a display to open it
// on, so that a headless machine gets one line instead of SDL's failure deep in the start.
//   - SDL_VIDEODRIVER unset, x11 or wayland, and neither DISPLAY nor WAYLAND_DISPLAY set:
//     InputError("drive", "DISPLAY", "not set: ... (run under X, or xvfb-run on a headless
//     machine)");
//   - SDL's video does not start (SDL_InitSubSystem(SDL_INIT_VIDEO) fails, e.g. DISPLAY names
//     no running X server): InputError("drive", "DISPLAY", SDL's error and DISPLAY's value).
// Other drivers (SDL_VIDEODRIVER=dummy, offscreen, kmsdrm) need no DISPLAY and are only started.
// The CLI prints an InputError on one line and exits with 2 (src/cli/main.cc).
#include <string>

namespace teleopsim::drive {

void RequireDisplay();

// The check without SDL, on given environment values (nullptr = unset): the one-line message
// when there is no display to use, else "".
std::string MissingDisplay(const char* videodriver, const char* display, const char* wayland_display);

}  // namespace teleopsim::drive
