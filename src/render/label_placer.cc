#include "src/render/label_placer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "src/render/style.h"

namespace teleopsim::render {

using Eigen::Vector2d;

void LabelPlacer::Build(const cv::Mat& img, const cv::Rect& map) {
  map_ = map;
  cv::Mat small, gray, grad, ink, asphalt;
  cv::resize(img, small, cv::Size(), kScale, kScale, cv::INTER_AREA);
  cv::cvtColor(small, gray, cv::COLOR_BGR2GRAY);
  cv::morphologyEx(gray, grad, cv::MORPH_GRADIENT, cv::Mat());
  cv::threshold(grad, ink, 8, 1, cv::THRESH_BINARY);
  cv::inRange(small, palette::kAsphalt - cv::Scalar::all(4), palette::kAsphalt + cv::Scalar::all(4), asphalt);
  ink.setTo(1, asphalt);
  cv::integral(ink, integral_, CV_32S);
}

cv::Rect LabelPlacer::Place(const cv::Size& size, const std::vector<Vector2d>& centres) {
  cv::Rect best;
  double best_score = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < centres.size(); ++i) {
    const cv::Rect r(static_cast<int>(std::lround(centres[i].x() - 0.5 * size.width)),
                     static_cast<int>(std::lround(centres[i].y() - 0.5 * size.height)), size.width,
                     size.height);
    if ((r & map_) != r) continue;
    double score = Ink(r) + 2.0 * static_cast<double>(i);  // mild preference for early candidates
    for (const auto& q : placed_) score += 4.0 * (r & q).area();
    if (score < best_score) {
      best_score = score;
      best = r;
    }
  }
  if (best.area() == 0 && !centres.empty()) {  // nothing fits inside: clamp the first one in
    best = cv::Rect(static_cast<int>(centres[0].x() - 0.5 * size.width),
                    static_cast<int>(centres[0].y() - 0.5 * size.height), size.width, size.height);
    best.x = std::clamp(best.x, map_.x, std::max(map_.x, map_.br().x - size.width));
    best.y = std::clamp(best.y, map_.y, std::max(map_.y, map_.br().y - size.height));
  }
  placed_.push_back(best);
  return best;
}

double LabelPlacer::Ink(const cv::Rect& r) const {
  const cv::Rect rs(static_cast<int>(r.x * kScale), static_cast<int>(r.y * kScale),
                    static_cast<int>(std::ceil(r.width * kScale)),
                    static_cast<int>(std::ceil(r.height * kScale)));
  const cv::Rect c = rs & cv::Rect(0, 0, integral_.cols - 1, integral_.rows - 1);
  if (c.area() == 0) return 0;
  const int n = integral_.at<int>(c.y, c.x) + integral_.at<int>(c.br().y, c.br().x) -
                integral_.at<int>(c.y, c.br().x) - integral_.at<int>(c.br().y, c.x);
  return n / (kScale * kScale);
}

std::vector<Vector2d> AroundPolygon(const std::vector<Vector2d>& px, double push_px, const cv::Size& label) {
  std::vector<Vector2d> out;
  Vector2d c(0, 0);
  for (const auto& q : px) c += q;
  if (!px.empty()) c /= static_cast<double>(px.size());
  const std::size_t step = std::max<std::size_t>(1, px.size() / 24);
  for (std::size_t i = 0; i < px.size(); i += step) {
    Vector2d d = px[i] - c;
    if (d.norm() < 1e-9) continue;
    d.normalize();
    out.push_back(px[i] +
                  d.cwiseProduct(Vector2d(push_px + 0.5 * label.width, push_px + 0.5 * label.height)));
  }
  out.push_back(c);
  return out;
}

}  // namespace teleopsim::render
