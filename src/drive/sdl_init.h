#pragma once
// The one place src/drive/ starts SDL subsystems, so that every start sets the same hints
// first: SDL installs no signal handlers (SdlInput owns SIGINT, so Ctrl-C is "interrupt
// (Ctrl-C)", not a quit event), and joystick events arrive while the window is not focused
// (a wheel keeps working when the person clicks elsewhere). Each InitSdlSubsystems is paired
// with SDL_QuitSubSystem(flags) (SDL counts them).
#include <SDL.h>

#include <stdexcept>
#include <string>

namespace teleopsim::drive {

inline void SetSdlHints() {
  SDL_SetHint(SDL_HINT_NO_SIGNAL_HANDLERS, "1");
  SDL_SetHint(SDL_HINT_JOYSTICK_ALLOW_BACKGROUND_EVENTS, "1");
}

// Throws std::runtime_error with SDL's error when a subsystem does not start.
inline void InitSdlSubsystems(Uint32 flags) {
  SetSdlHints();
  if (SDL_InitSubSystem(flags) != 0)
    throw std::runtime_error(std::string("SDL_InitSubSystem: ") + SDL_GetError());
}

}  // namespace teleopsim::drive
