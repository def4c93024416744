// Rendering speed (issue 6 target: all images of a ~1 km track with 4 modes and 10,000
// samples each in under 2 s). One iteration = the whole set a `run --mode all` writes:
// overlay_all.png, one overlay per section (6), signals.png and rms_by_section.png.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "src/render/bars.h"
#include "src/render/overlay.h"
#include "src/render/signals.h"
#include "tests/render/synthetic_scene.h"

namespace teleopsim::render {
namespace {

const Scene& BenchScene() {
  static const Scene scene = testing::MakeSyntheticScene(10000, 4);
  return scene;
}

std::vector<BarGroup> Groups(const Scene& scene) {
  std::vector<BarGroup> groups;
  for (const auto& sec : scene.sections) {
    BarGroup g{sec.id, {}, {}};
    for (std::size_t i = 0; i < scene.modes.size(); ++i) g.values.push_back(0.1 * (i + 1));
    groups.push_back(g);
  }
  return groups;
}

std::string OutDir() {
  const auto dir = std::filesystem::temp_directory_path() / "teleopsim_render_bench";
  std::filesystem::create_directories(dir);
  return dir.string();
}

void BM_RenderAllImages(benchmark::State& state) {
  const Scene& scene = BenchScene();
  const std::string dir = OutDir();
  std::vector<std::string> modes;
  for (const auto& m : scene.modes) modes.push_back(m.mode);
  const auto groups = Groups(scene);
  for (auto _ : state) {
    RenderOverlayAll(scene, dir + "/overlay_all.png");
    for (const auto& sec : scene.sections) RenderOverlaySection(scene, sec, dir + "/" + OverlayFileName(sec));
    RenderSignals(scene, dir + "/signals.png");
    RenderRmsBars(modes, groups, dir + "/rms_by_section.png", "RMS lateral deviation by section");
  }
  state.counters["images"] = static_cast<double>(scene.sections.size() + 3);
}
BENCHMARK(BM_RenderAllImages)->Unit(benchmark::kMillisecond);

// The parts, to see where the time goes: drawing only (no PNG encoding) and encoding only.
void BM_DrawOverlayAll(benchmark::State& state) {
  const Scene& scene = BenchScene();
  const Bounds view = OverallView(scene);
  for (auto _ : state) benchmark::DoNotOptimize(DrawOverlay(scene, view, "bench", nullptr, {}));
}
BENCHMARK(BM_DrawOverlayAll)->Unit(benchmark::kMillisecond);

void BM_DrawSignals(benchmark::State& state) {
  const Scene& scene = BenchScene();
  for (auto _ : state) benchmark::DoNotOptimize(DrawSignals(scene));
}
BENCHMARK(BM_DrawSignals)->Unit(benchmark::kMillisecond);

void BM_EncodeOverlayPng(benchmark::State& state) {
  const Scene& scene = BenchScene();
  const cv::Mat img = DrawOverlay(scene, OverallView(scene), "bench", nullptr, {});
  std::vector<unsigned char> buf;
  for (auto _ : state) {
    cv::imencode(".png", img, buf, {cv::IMWRITE_PNG_COMPRESSION, 3});
    benchmark::DoNotOptimize(buf.data());
  }
}
BENCHMARK(BM_EncodeOverlayPng)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace teleopsim::render
