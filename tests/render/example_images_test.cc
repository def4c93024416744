// Renders the whole image set for the synthetic scene (tests/render/synthetic_scene.h) into
// $TELEOPSIM_RENDER_EXAMPLES_DIR, or BUILD/render_examples, so a person can look at them;
// asserts every file is there and decodes at the size the layout promises.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <string>

#include "src/render/bars.h"
#include "src/render/overlay.h"
#include "src/render/signals.h"
#include "tests/render/synthetic_scene.h"

namespace teleopsim::render {
namespace {

std::filesystem::path ExampleDir() {
  const char* env = std::getenv("TELEOPSIM_RENDER_EXAMPLES_DIR");
  std::filesystem::path dir = env != nullptr ? env : std::string(TELEOPSIM_BINARY_DIR) + "/render_examples";
  std::filesystem::create_directories(dir);
  return dir;
}

// Per-section RMS of the recorded lateral deviation over samples (uniform in s here, so
// this equals the eq. 34 distance integral up to discretisation): only for the example bars.
std::vector<BarGroup> SectionRms(const Scene& scene) {
  std::vector<BarGroup> groups;
  for (const auto& sec : scene.sections) {
    BarGroup g{sec.id, {}, {}};
    for (const auto& m : scene.modes) {
      double sum = 0;
      int n = 0;
      for (std::size_t i = 0; i < m.s_m.size(); ++i) {
        if (m.s_m[i] < sec.start_m || m.s_m[i] > sec.end_m) continue;
        sum += m.lateral_m[i] * m.lateral_m[i];
        ++n;
      }
      g.values.push_back(n > 0 ? std::sqrt(sum / n) : std::nan(""));
    }
    groups.push_back(g);
  }
  return groups;
}

TEST(ExampleImages, WholeSetForSyntheticScene) {
  const Scene scene = testing::MakeSyntheticScene(2000, 4);
  const std::filesystem::path dir = ExampleDir();

  const OverlayResult all = RenderOverlayAll(scene, (dir / "overlay_all.png").string());
  cv::Mat img = cv::imread((dir / "overlay_all.png").string());
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.cols, 1600);
  EXPECT_EQ(img.size(), all.size);

  for (const auto& sec : scene.sections) {
    const std::string path = (dir / OverlayFileName(sec)).string();
    const OverlayResult r = RenderOverlaySection(scene, sec, path);
    img = cv::imread(path);
    ASSERT_FALSE(img.empty()) << path;
    EXPECT_EQ(img.size(), r.size) << path;
  }

  RenderSignals(scene, (dir / "signals.png").string());
  img = cv::imread((dir / "signals.png").string());
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.rows, SignalsHeight({}));

  std::vector<std::string> modes;
  for (const auto& m : scene.modes) modes.push_back(m.mode);
  std::vector<BarGroup> groups = SectionRms(scene);
  RenderRmsBars(modes, groups, (dir / "rms_by_section.png").string(), "RMS lateral deviation by section");
  // Sweep-style bars: the same values with a +-15 % "confidence interval", and long group
  // labels (id and name, split over two lines where they do not fit).
  for (std::size_t k = 0; k < groups.size(); ++k) {
    for (double v : groups[k].values) groups[k].errors.push_back(0.15 * v);
    groups[k].section = scene.sections[k].id + ": " + scene.sections[k].name;
  }
  RenderRmsBars(modes, groups, (dir / "rms_by_section_sweep.png").string(),
                "RMS lateral deviation by section, 20 seeds (95 % CI)");
  img = cv::imread((dir / "rms_by_section_sweep.png").string());
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.size(), cv::Size(1600, 900));
}

}  // namespace
}  // namespace teleopsim::render
