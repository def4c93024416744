#include "src/drive/display_check.h"

#include <SDL.h>

#include <cstdlib>

#include "common/errors.h"
#include "src/drive/sdl_init.h"

namespace teleopsim::drive {
namespace {

bool Set(const char* v) { return v != nullptr && v[0] != '\0'; }

}  // namespace

std::string MissingDisplay(const char* videodriver, const char* display, const char* wayland_display) {
  const std::string driver = Set(videodriver) ? videodriver : "";
  if (driver == "x11" && !Set(display)) {
    return "not set, and SDL_VIDEODRIVER=x11 needs it: the station window needs a display (run under X, or "
           "under "
           "xvfb-run on a headless machine)";
  }
  if (driver == "wayland" && !Set(wayland_display)) {
    return "WAYLAND_DISPLAY is not set, and SDL_VIDEODRIVER=wayland needs it: the station window needs a "
           "display "
           "(run under a Wayland session, or under xvfb-run with SDL_VIDEODRIVER=x11)";
  }
  if (driver.empty() && !Set(display) && !Set(wayland_display)) {
    return "not set (nor WAYLAND_DISPLAY): the station window needs a display (run under X, or under "
           "xvfb-run on a "
           "headless machine)";
  }
  return "";
}

void RequireDisplay() {
  const char* display = std::getenv("DISPLAY");
  const std::string missing =
      MissingDisplay(std::getenv("SDL_VIDEODRIVER"), display, std::getenv("WAYLAND_DISPLAY"));
  if (!missing.empty()) throw InputError("drive", "DISPLAY", missing);
  SetSdlHints();
  if (SDL_InitSubSystem(SDL_INIT_VIDEO) != 0) {
    std::string err = SDL_GetError();
    for (char& c : err) {
      if (c == '\n' || c == '\r') c = ' ';
    }
    throw InputError("drive", "DISPLAY",
                     std::string("SDL's video does not start with DISPLAY=") +
                         (Set(display) ? display : "(unset)") + ": " + err);
  }
  SDL_QuitSubSystem(SDL_INIT_VIDEO);
}

}  // namespace teleopsim::drive
