#include "src/drive/station_window.h"

#include <stdexcept>

#include "common/errors.h"
#include "src/drive/sdl_init.h"

namespace teleopsim::drive {
namespace {

[[noreturn]] void Fail(const std::string& what) { throw std::runtime_error(what + ": " + SDL_GetError()); }

}  // namespace

StationWindow::StationWindow(const std::string& title, int width, int height) {
  TELEOPSIM_CHECK(width > 0 && height > 0, "StationWindow needs a positive size");
  InitSdlSubsystems(SDL_INIT_VIDEO);
  window_ = SDL_CreateWindow(title.c_str(), SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED, width, height,
                             SDL_WINDOW_SHOWN | SDL_WINDOW_RESIZABLE);
  if (!window_) {
    SDL_QuitSubSystem(SDL_INIT_VIDEO);
    Fail("SDL_CreateWindow");
  }
  // No vsync: Show must not block the paced loop for a display refresh (src/drive/pacer.h).
  renderer_ = SDL_CreateRenderer(window_, -1, SDL_RENDERER_ACCELERATED);
  if (!renderer_) renderer_ = SDL_CreateRenderer(window_, -1, SDL_RENDERER_SOFTWARE);
  if (!renderer_) {
    SDL_DestroyWindow(window_);
    SDL_QuitSubSystem(SDL_INIT_VIDEO);
    Fail("SDL_CreateRenderer");
  }
  SDL_SetHint(SDL_HINT_RENDER_SCALE_QUALITY, "linear");
}

StationWindow::~StationWindow() {
  if (texture_) SDL_DestroyTexture(texture_);
  SDL_DestroyRenderer(renderer_);
  SDL_DestroyWindow(window_);
  SDL_QuitSubSystem(SDL_INIT_VIDEO);
}

std::string StationWindow::RendererName() const {
  SDL_RendererInfo info;
  if (SDL_GetRendererInfo(renderer_, &info) != 0 || !info.name) return "unknown";
  return info.name;
}

Uint32 StationWindow::WindowId() const { return SDL_GetWindowID(window_); }

void StationWindow::Show(const cv::Mat& bgr) {
  TELEOPSIM_CHECK(bgr.type() == CV_8UC3 && !bgr.empty(),
                  "StationWindow::Show needs a non-empty CV_8UC3 picture");
  if (!texture_ || bgr.size() != texture_size_) {
    if (texture_) SDL_DestroyTexture(texture_);
    texture_ =
        SDL_CreateTexture(renderer_, SDL_PIXELFORMAT_BGR24, SDL_TEXTUREACCESS_STREAMING, bgr.cols, bgr.rows);
    if (!texture_) Fail("SDL_CreateTexture");
    texture_size_ = bgr.size();
    // Scale the picture to the window, aspect kept (letterbox bars in black).
    SDL_RenderSetLogicalSize(renderer_, bgr.cols, bgr.rows);
  }
  if (SDL_UpdateTexture(texture_, nullptr, bgr.data, static_cast<int>(bgr.step[0])) != 0)
    Fail("SDL_UpdateTexture");
  Draw();
  SDL_RenderPresent(renderer_);
  ++frames_;
}

void StationWindow::Draw() {
  SDL_SetRenderDrawColor(renderer_, 0, 0, 0, 255);
  SDL_RenderClear(renderer_);
  SDL_RenderCopy(renderer_, texture_, nullptr, nullptr);
}

cv::Mat StationWindow::ReadBack() {
  if (!texture_) return {};
  Draw();
  int w = 0, h = 0;
  if (SDL_GetRendererOutputSize(renderer_, &w, &h) != 0) Fail("SDL_GetRendererOutputSize");
  cv::Mat out(h, w, CV_8UC3);
  // Logical size scaling applies to reads too: read the whole output in physical pixels.
  SDL_RenderSetLogicalSize(renderer_, 0, 0);
  const int rc = SDL_RenderReadPixels(renderer_, nullptr, SDL_PIXELFORMAT_BGR24, out.data,
                                      static_cast<int>(out.step[0]));
  SDL_RenderSetLogicalSize(renderer_, texture_size_.width, texture_size_.height);
  if (rc != 0) Fail("SDL_RenderReadPixels");
  return out;
}

}  // namespace teleopsim::drive
