#pragma once
// StationWindow: the control station's window for `teleopsim drive`: shows a BGR picture (the
// station's view, src/render/station_view.h) as it is, scaled to the window with its aspect
// kept (letterboxed). An SDL window, a renderer (accelerated when the video driver has one, else
// SDL's software renderer) and a streaming BGR24 texture, re-created when the picture's size
// changes.
// It reads no events: SdlInput::Pump (src/drive/input_device.h) reads SDL's one event queue and
// ends the session on this window's close (SDL_WINDOWEVENT_CLOSE, SDL_QUIT). Construct it after
// RequireDisplay (src/drive/display_check.h), on the main thread, and Show on that thread.
#include <SDL.h>

#include <opencv2/core.hpp>
#include <string>

namespace teleopsim::drive {

class StationWindow {
 public:
  // Starts SDL's video subsystem; a window of width x height pixels (resizable). Throws
  // std::runtime_error with SDL's error when the window or a renderer cannot be made.
  StationWindow(const std::string& title, int width, int height);
  ~StationWindow();
  StationWindow(const StationWindow&) = delete;
  StationWindow& operator=(const StationWindow&) = delete;

  // Uploads `bgr` (CV_8UC3, any size, continuous or not) and presents it.
  void Show(const cv::Mat& bgr);

  std::string RendererName() const;  // "software", "opengl", ...
  Uint32 WindowId() const;           // SDL's id (SDL_WINDOWEVENT's windowID)
  long FramesShown() const { return frames_; }
  cv::Size TextureSize() const { return texture_size_; }
  // For tests: draws the last picture again into the renderer's target and reads it back as
  // BGR (the renderer's output size), without presenting. Empty before the first Show.
  cv::Mat ReadBack();

 private:
  void Draw();

  SDL_Window* window_ = nullptr;
  SDL_Renderer* renderer_ = nullptr;
  SDL_Texture* texture_ = nullptr;
  cv::Size texture_size_{0, 0};
  long frames_ = 0;
};

}  // namespace teleopsim::drive
