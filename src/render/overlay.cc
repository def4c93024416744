#include "src/render/overlay.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <numbers>
#include <opencv2/imgproc.hpp>

#include "common/units.h"
#include "src/render/canvas.h"
#include "src/render/label_placer.h"
#include "src/render/lanes.h"
#include "src/render/plot.h"
#include "src/render/style.h"

namespace teleopsim::render {
namespace {

using Eigen::Vector2d;
using Polyline = std::vector<Vector2d>;

Vector2d Left(const Vector2d& t) { return {-t.y(), t.x()}; }

Polyline ToPixels(const WorldToPixel& w2p, const Polyline& world) {
  Polyline out;
  out.reserve(world.size());
  for (const auto& p : world) out.push_back(w2p.ToPixel(p));
  return out;
}

Polyline TracePoints(const ModeTrace& m) {
  const std::size_t n = std::min(m.x_m.size(), m.y_m.size());
  Polyline out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) out.emplace_back(m.x_m[i], m.y_m[i]);
  return out;
}

Bounds PolylineBounds(const Polyline& pts) {
  Bounds b;
  for (const auto& p : pts) b.Extend(p);
  return b;
}

bool Overlaps(const Bounds& a, const Bounds& b) {
  return a.Valid() && b.Valid() && a.min.x() <= b.max.x() && b.min.x() <= a.max.x() &&
         a.min.y() <= b.max.y() && b.min.y() <= a.max.y();
}

void PadView(Bounds& b, const OverlayOptions& o, double min_m) {
  if (!b.Valid()) return;
  b.Pad(std::max(min_m, o.margin_fraction * std::max(b.Width(), b.Height())));
}

std::vector<Vector2d> Corners(const Footprint& f) {
  const Vector2d e(std::cos(f.yaw), std::sin(f.yaw));
  const Vector2d l = Left(e);
  const Vector2d c(f.x, f.y);
  const double a = 0.5 * f.length_m, b = 0.5 * f.width_m;
  return {c + a * e + b * l, c - a * e + b * l, c - a * e - b * l, c + a * e - b * l};
}

Vector2d Centroid(const Polyline& p) {
  Vector2d s(0, 0);
  for (const auto& q : p) s += q;
  return p.empty() ? s : Vector2d(s / static_cast<double>(p.size()));
}

// "from SW": where the wind comes from, 8-point compass (meteorological convention).
std::string CompassFrom(const Vector2d& wind) {
  static const char* kNames[] = {"E", "NE", "N", "NW", "W", "SW", "S", "SE"};
  const double a = std::atan2(-wind.y(), -wind.x());  // direction the air comes from
  int k = static_cast<int>(std::lround(a / (std::numbers::pi / 4)));
  k = ((k % 8) + 8) % 8;
  return kNames[k];
}

// 0.3 -> "0.3", 0.25 -> "0.25", 1 -> "1".
std::string ShortNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

// 1, 2, 5 x 10^k metres, the largest not exceeding target_m.
double ScaleBarLength(double target_m) {
  const double mag = std::pow(10.0, std::floor(std::log10(target_m)));
  for (double m : {5.0, 2.0, 1.0}) {
    if (m * mag <= target_m) return m * mag;
  }
  return mag;
}

// Text in a white box with a thin frame, inside `box` (as returned by LabelPlacer).
void BoxedText(cv::Mat& img, const std::string& s, const cv::Rect& box, const TextStyle& st, bool frame) {
  cv::rectangle(img, box, palette::kWhite, cv::FILLED);
  if (frame) cv::rectangle(img, box, palette::kTextMuted, 1, cv::LINE_8);
  DrawText(img, s, {box.x + box.width / 2, box.y + box.height / 2}, st, HAlign::kCenter, VAlign::kMiddle,
           nullptr, 0);
}

cv::Size PaddedTextSize(const std::string& s, const TextStyle& st, int pad) {
  const cv::Size t = TextSize(s, st);
  return {t.width + 2 * pad, t.height + 2 * pad};
}

// "collision" -> "collisions", "red_light_violation" -> "red-light violations" (n > 1).
std::string EventNoun(const std::string& kind, int n) {
  std::string noun;
  if (kind == "aeb") {
    noun = "AEB activation";
  } else if (kind == "red_light_violation") {
    noun = "red-light violation";
  } else {
    noun = kind;
    std::replace(noun.begin(), noun.end(), '_', ' ');
  }
  return n == 1 ? noun : std::to_string(n) + " " + noun + "s";
}

}  // namespace

std::string MergedEventLabel(const std::vector<const Event*>& events) {
  std::vector<std::string> modes, plain;
  std::map<std::string, std::vector<std::pair<std::string, int>>> kinds;  // mode -> (kind, count)
  std::map<std::string, int> plain_count;
  for (const Event* e : events) {
    if (e->kind.empty()) {
      if (plain_count[e->label]++ == 0) plain.push_back(e->label);
      continue;
    }
    auto& list = kinds[e->mode];
    if (list.empty()) modes.push_back(e->mode);
    auto it = std::find_if(list.begin(), list.end(), [&](const auto& k) { return k.first == e->kind; });
    if (it == list.end()) {
      list.emplace_back(e->kind, 1);
    } else {
      ++it->second;
    }
  }
  std::string out;
  const auto append = [&](const std::string& part) { out += (out.empty() ? "" : "; ") + part; };
  for (const auto& m : modes) {
    std::string part = m.empty() ? std::string() : m + ": ";
    for (std::size_t i = 0; i < kinds[m].size(); ++i)
      part += (i ? ", " : "") + EventNoun(kinds[m][i].first, kinds[m][i].second);
    append(part);
  }
  for (const auto& l : plain) {
    const int n = plain_count[l];
    if (!l.empty()) append(n == 1 ? l : l + " x" + std::to_string(n));
  }
  return out;
}

namespace {

class OverlayPainter {
 public:
  OverlayPainter(const Scene& scene, const OverlayOptions& o, cv::Mat& img, const WorldToPixel& w2p,
                 const cv::Rect& map)
      : scene_(scene), o_(o), img_(img), w2p_(w2p), map_(map) {
    view_.Extend(w2p.ToWorld(Vector2d(map.x, map.y)));
    view_.Extend(w2p.ToWorld(Vector2d(map.x + map.width, map.y + map.height)));
  }

  bool InView(const Polyline& world) const { return Overlaps(PolylineBounds(world), view_); }
  bool InMap(const Vector2d& px) const {
    return px.x() >= map_.x && px.x() < map_.br().x && px.y() >= map_.y && px.y() < map_.br().y;
  }

  // Snapshot of what is drawn so far, for placing the labels drawn after it.
  void BuildPlacer() {
    placer_.Build(img_, map_);
    placer_.Reserve(scale_bar_);
  }

  void Lanes() {
    // Asphalt first for every lane, so markings are never covered by a neighbour's fill.
    std::vector<const LaneShape*> visible;
    for (const auto& lane : scene_.lanes) {
      Bounds b = PolylineBounds(lane.shape);
      b.Pad(lane.width_m);
      if (Overlaps(b, view_)) visible.push_back(&lane);
    }
    DrawLanesTopDown(
        img_, visible, [this](const Vector2d& p) { return w2p_.ToPixel(p); }, w2p_.px_per_m,
        o_.markings_min_lane_px);
  }

  void Friction() {
    if (scene_.friction.empty()) return;
    std::vector<Polyline> polys;
    for (const auto& f : scene_.friction) polys.push_back(ToPixels(w2p_, f.polygon));
    FillPolygonsBlended(img_, polys, {palette::kFrictionFill}, 0.6);
    for (const auto& f : scene_.friction)
      DrawPolygonOutline(img_, ToPixels(w2p_, f.polygon), palette::kFrictionEdge, 2);
  }

  void FrictionLabels() {
    TextStyle st = text::kNormal;
    st.color = palette::kFrictionEdge * 0.6;
    for (const auto& f : scene_.friction) {
      const Polyline px = ToPixels(w2p_, f.polygon);
      if (px.size() < 3 || !InView(f.polygon)) continue;
      const std::string label = "mu = " + ShortNumber(f.mu);
      const cv::Size size = PaddedTextSize(label, st, 4);
      BoxedText(img_, label, placer_.Place(size, AroundPolygon(px, 8, size)), st, false);
    }
  }

  void Wind() {
    wind_anchors_.clear();
    wind_spacing_.clear();
    if (scene_.wind.empty()) return;
    std::vector<Polyline> polys;
    for (const auto& w : scene_.wind) polys.push_back(ToPixels(w2p_, w.polygon));
    FillPolygonsBlended(img_, polys, {palette::kWindFill}, 0.35);
    for (const auto& w : scene_.wind) {
      const Polyline px = ToPixels(w2p_, w.polygon);
      if (px.size() < 3) {
        wind_anchors_.emplace_back();
        wind_spacing_.push_back(0);
        continue;
      }
      DrawDashedPolyline(
          img_,
          [&] {
            Polyline c = px;
            c.push_back(px.front());
            return c;
          }(),
          palette::kWind, 1, 10, 6);
      std::vector<cv::Point> poly;
      for (const auto& p : px) poly.emplace_back(int(std::lround(p.x())), int(std::lround(p.y())));
      const cv::Rect box = cv::boundingRect(poly) & map_;
      // Arrow grid: spacing from the zone's size on screen, so a small zone still gets a few.
      const int spacing = std::clamp(std::min(box.width, box.height) * 2 / 5, 45, 110);
      std::vector<Vector2d> anchors;
      for (int v = box.y + spacing / 2; v < box.y + box.height; v += spacing) {
        for (int u = box.x + spacing / 2; u < box.x + box.width; u += spacing) {
          if (cv::pointPolygonTest(poly, cv::Point2f(u, v), false) > 0) anchors.emplace_back(u, v);
        }
      }
      if (anchors.empty()) anchors.push_back(Centroid(px));
      wind_anchors_.push_back(anchors);
      wind_spacing_.push_back(spacing);
    }
  }

  // Arrows pointing where the air goes, drawn after the road and only where they do not
  // cross asphalt, so they never hide a driven path; a zone with none free keeps one.
  void WindArrows() {
    for (std::size_t k = 0; k < scene_.wind.size() && k < wind_anchors_.size(); ++k) {
      const WindZone& w = scene_.wind[k];
      const double speed = w.wind_mps.norm();
      if (speed <= 1e-9 || wind_anchors_[k].empty()) continue;
      const Vector2d dir_px = Vector2d(w.wind_mps.x(), -w.wind_mps.y()) / speed;  // image v points south
      const double len = std::min(56.0, 0.55 * wind_spacing_[k]);
      auto on_road = [&](const Vector2d& p) {
        const cv::Point q(static_cast<int>(std::lround(p.x())), static_cast<int>(std::lround(p.y())));
        if (!map_.contains(q)) return true;
        const cv::Vec3b c = img_.at<cv::Vec3b>(q);
        return std::abs(c[0] - palette::kAsphalt[0]) < 40 && std::abs(c[1] - palette::kAsphalt[1]) < 40 &&
               std::abs(c[2] - palette::kAsphalt[2]) < 40 && std::abs(c[0] - c[2]) < 25;  // grey, not teal
      };
      std::vector<Vector2d> free;
      for (const auto& a : wind_anchors_[k]) {
        bool clear = true;
        for (double t : {-0.5, -0.25, 0.0, 0.25, 0.5}) clear = clear && !on_road(a + t * len * dir_px);
        if (clear) free.push_back(a);
      }
      if (free.empty()) free.push_back(wind_anchors_[k].front());
      for (const auto& a : free) {
        cv::arrowedLine(img_, ToFixed(a - 0.5 * len * dir_px), ToFixed(a + 0.5 * len * dir_px),
                        palette::kWind, 2, cv::LINE_AA, kShift, 0.3);
      }
      wind_anchors_[k] = free;  // labels go next to the arrows actually drawn
    }
  }

  void WindLabels() {
    TextStyle st = text::kNormal;
    st.color = palette::kWind;
    for (std::size_t k = 0; k < scene_.wind.size(); ++k) {
      const WindZone& w = scene_.wind[k];
      const Polyline px = ToPixels(w2p_, w.polygon);
      if (px.size() < 3 || !InView(w.polygon)) continue;
      const double speed = w.wind_mps.norm();
      const std::string label = "wind " + FormatNumber(MpsToKmh(speed), 0) + " km/h" +
                                (speed > 1e-9 ? " from " + CompassFrom(w.wind_mps) : std::string());
      const cv::Size size = PaddedTextSize(label, st, 4);
      std::vector<Vector2d> cands;
      for (const auto& a : wind_anchors_[k]) {
        for (double dv : {38.0, -38.0}) cands.push_back(a + Vector2d(0, dv));
      }
      const auto around = AroundPolygon(px, 8, size);
      cands.insert(cands.end(), around.begin(), around.end());
      BoxedText(img_, label, placer_.Place(size, cands), st, false);
    }
  }

  void WindWash() {
    if (scene_.wind.empty()) return;
    std::vector<Polyline> polys;
    for (const auto& w : scene_.wind) polys.push_back(ToPixels(w2p_, w.polygon));
    FillPolygonsBlended(img_, polys, {palette::kWindFill}, 0.2);
  }

  // Which footprints this view draws (overlay.h, "Traffic"): all of them without a traffic
  // mode; else the snapshots nearest to traffic_instants instants at which that mode's ego was
  // inside the view, spread evenly over its samples there.
  void SelectTraffic() {
    traffic_.clear();
    instants_.clear();
    if (scene_.traffic_mode.empty()) {
      for (const auto& f : scene_.traffic) traffic_.push_back(&f);
      return;
    }
    const auto m = std::find_if(scene_.modes.begin(), scene_.modes.end(),
                                [&](const ModeTrace& t) { return t.mode == scene_.traffic_mode; });
    if (m == scene_.modes.end()) return;
    std::vector<double> inside;
    const std::size_t n = std::min({m->t_s.size(), m->x_m.size(), m->y_m.size()});
    for (std::size_t i = 0; i < n; ++i) {
      const Vector2d p(m->x_m[i], m->y_m[i]);
      if (p.x() >= view_.min.x() && p.x() <= view_.max.x() && p.y() >= view_.min.y() &&
          p.y() <= view_.max.y())
        inside.push_back(m->t_s[i]);
    }
    std::vector<double> snaps;
    for (const auto& f : scene_.traffic) snaps.push_back(f.t_s);
    std::sort(snaps.begin(), snaps.end());
    snaps.erase(std::unique(snaps.begin(), snaps.end()), snaps.end());
    if (inside.empty() || snaps.empty()) return;
    const int k = std::max(1, o_.traffic_instants);
    for (int j = 0; j < k; ++j) {
      const std::size_t idx =
          k == 1
              ? inside.size() / 2
              : static_cast<std::size_t>(std::lround(j * (inside.size() - 1) / static_cast<double>(k - 1)));
      const double t = inside[idx];
      const auto it = std::lower_bound(snaps.begin(), snaps.end(), t);
      double best = it == snaps.end() ? snaps.back() : *it;
      if (it != snaps.begin() && std::abs(*(it - 1) - t) <= std::abs(best - t)) best = *(it - 1);
      if (std::abs(best - t) > o_.traffic_max_offset_s) continue;
      if (std::find(instants_.begin(), instants_.end(), best) == instants_.end()) instants_.push_back(best);
    }
    for (const auto& f : scene_.traffic)
      if (std::find(instants_.begin(), instants_.end(), f.t_s) != instants_.end()) traffic_.push_back(&f);
  }

  void Traffic() {
    // One blend per footprint: their boxes are tiny, and far-apart vehicles would otherwise
    // make one box as large as the map.
    for (const Footprint* f : traffic_) {
      FillPolygonsBlended(img_, {ToPixels(w2p_, Corners(*f))},
                          {f->ego ? ModeColor(f->mode) : palette::kTraffic}, 0.45);
    }
    for (const Footprint* f : traffic_) {
      const cv::Scalar c = f->ego ? ModeColor(f->mode) : palette::kTraffic * 0.75;
      DrawPolygonOutline(img_, ToPixels(w2p_, Corners(*f)), c, 1);
    }
  }

  // "t = 42.5 s" beside the traffic mode's ego at each instant drawn, so footprints of one
  // instant read together.
  void TrafficLabels() {
    if (scene_.traffic_mode.empty()) return;
    TextStyle st = text::kSmall;
    st.color = ModeColor(scene_.traffic_mode) * 0.8;
    for (double t : instants_) {
      for (const Footprint* f : traffic_) {
        if (!f->ego || f->mode != scene_.traffic_mode || f->t_s != t) continue;
        const Vector2d p = w2p_.ToPixel(Vector2d(f->x, f->y));
        if (!InMap(p)) continue;
        const std::string label = "t = " + FormatNumber(t, 1) + " s";
        const cv::Size size = PaddedTextSize(label, st, 3);
        const double r = 0.5 * f->length_m * w2p_.px_per_m + 6;
        const double dx = r + 0.5 * size.width, dy = r + 0.5 * size.height;
        BoxedText(img_, label,
                  placer_.Place(size, {p - Vector2d(0, dy), p + Vector2d(0, dy), p + Vector2d(dx, 0),
                                       p - Vector2d(dx, 0), p + Vector2d(dx, -dy), p - Vector2d(dx, dy)}),
                  st, false);
        break;
      }
    }
  }

  void Paths() {
    const int t = w2p_.px_per_m >= 8 ? 3 : 2;
    for (const auto& m : scene_.modes)
      DrawPolyline(img_, ToPixels(w2p_, TracePoints(m)), ModeColor(m.mode), t);
  }

  void Reference() {
    if (scene_.reference.Empty()) return;
    Polyline px;
    px.reserve(scene_.reference.Samples().size());
    for (const auto& s : scene_.reference.Samples()) px.push_back(w2p_.ToPixel(Vector2d(s.x, s.y)));
    DrawDashedPolyline(img_, px, palette::kReference, o_.reference_thickness_px, o_.reference_dash_on_px,
                       o_.reference_dash_off_px);
  }

  // Events whose markers would overlap (centres closer than a marker's diameter) become one
  // marker at the first one's place with one merged label.
  void ClusterEvents() {
    clusters_.clear();
    constexpr double kMergePx = 20;
    for (const auto& e : scene_.events) {
      const Vector2d p = w2p_.ToPixel(Vector2d(e.x, e.y));
      auto it = std::find_if(clusters_.begin(), clusters_.end(),
                             [&](const EventCluster& c) { return (c.p - p).norm() < kMergePx; });
      if (it == clusters_.end()) {
        clusters_.push_back({p, {&e}});
      } else {
        it->members.push_back(&e);
      }
    }
  }

  void Events() {
    ClusterEvents();
    for (const auto& cl : clusters_) {
      const Vector2d p = cl.p;
      const cv::Point c = ToFixed(p);
      constexpr int kR = 10;
      cv::circle(img_, c, kR << kShift, palette::kEvent, cv::FILLED, cv::LINE_AA, kShift);
      cv::circle(img_, c, kR << kShift, palette::kText, 2, cv::LINE_AA, kShift);
      const Vector2d d(5, 5);
      cv::line(img_, ToFixed(p - d), ToFixed(p + d), palette::kText, 2, cv::LINE_AA, kShift);
      cv::line(img_, ToFixed(p + Vector2d(5, -5)), ToFixed(p - Vector2d(5, -5)), palette::kText, 2,
               cv::LINE_AA, kShift);
    }
  }

  void EventLabels() {
    constexpr double kR = 10;
    for (const auto& cl : clusters_) {
      const Vector2d p = cl.p;
      const std::string label = MergedEventLabel(cl.members);
      if (label.empty() || !InMap(p)) continue;
      const cv::Size size = PaddedTextSize(label, text::kSmall, 4);
      const double dx = kR + 8 + 0.5 * size.width, dy = kR + 6 + 0.5 * size.height;
      const cv::Rect r = placer_.Place(
          size, {p + Vector2d(dx, 0), p - Vector2d(dx, 0), p - Vector2d(0, dy), p + Vector2d(0, dy),
                 p + Vector2d(dx, -dy), p + Vector2d(-dx, -dy), p + Vector2d(dx, dy), p + Vector2d(-dx, dy)});
      BoxedText(img_, label, r, text::kSmall, true);
    }
  }

  // A tick across the road at arc length s, and a label beside it on the left of travel.
  void SectionTick(double s, const std::string& label, bool strong) {
    if (scene_.reference.Empty()) return;
    const teleop::PathSample ps = scene_.reference.At(s);
    const Vector2d p = w2p_.ToPixel(Vector2d(ps.x, ps.y));
    const Vector2d n_px(-std::sin(ps.heading), -std::cos(ps.heading));  // left normal, v down
    // About a lane either side of the reference (which runs along a lane centre).
    const double half = std::max(12.0, 2.5 * w2p_.px_per_m);
    cv::line(img_, ToFixed(p - half * n_px), ToFixed(p + half * n_px), palette::kText, strong ? 3 : 2,
             cv::LINE_AA, kShift);
    ticks_.push_back({p, n_px, half, label, strong});
  }

  // Labels of the ticks, each on whichever side of the road is emptier, once everything
  // else is drawn (so the placer sees it).
  void SectionLabels() {
    for (const auto& t : ticks_) {
      if (!InMap(t.p)) continue;
      const TextStyle& st = t.strong ? text::kLabel : text::kNormal;
      const cv::Size size = PaddedTextSize(t.label, st, 4);
      std::vector<Vector2d> cands;
      for (double d : {10.0, 40.0, 80.0}) {
        for (double side : {1.0, -1.0}) {
          const Vector2d n = side * t.n_px;
          const Vector2d edge = t.p + (t.half + d) * n;
          cands.push_back(edge + Vector2d(0.5 * size.width * n.x(), 0.5 * size.height * n.y()));
        }
      }
      const cv::Rect r = placer_.Place(size, cands);
      // Leader from the tick end to the label when it sits away from the tick.
      const Vector2d c(r.x + 0.5 * r.width, r.y + 0.5 * r.height);
      const Vector2d end = t.p + ((c - t.p).dot(t.n_px) >= 0 ? t.half : -t.half) * t.n_px;
      if ((c - end).norm() > 0.5 * std::hypot(r.width, r.height) + 12) {
        cv::line(img_, ToFixed(end), ToFixed(c), palette::kTextMuted, 1, cv::LINE_AA, kShift);
      }
      BoxedText(img_, t.label, r, st, true);
    }
  }

  void Sections(const SectionMark* focus) {
    // A neighbour starting where the focus section starts or ends (within 1 m) shares its
    // tick: "E end / F start 641 m" rather than two labels on one spot.
    constexpr double kSameSpotM = 1.0;
    std::string start_extra, end_extra;
    for (const auto& sec : scene_.sections) {
      if (focus != nullptr && sec.id == focus->id) continue;
      if (focus != nullptr && std::abs(sec.start_m - focus->end_m) < kSameSpotM) {
        end_extra += " / " + sec.id + " start";
        continue;
      }
      if (focus != nullptr && std::abs(sec.end_m - focus->start_m) < kSameSpotM)
        start_extra = sec.id + " end / ";
      if (focus != nullptr && std::abs(sec.start_m - focus->start_m) < kSameSpotM) continue;
      const std::string label = focus == nullptr ? sec.id + "  " + sec.name : sec.id;
      SectionTick(sec.start_m, label, false);
    }
    if (focus != nullptr) {
      SectionTick(focus->start_m,
                  start_extra + focus->id + " start " + FormatNumber(focus->start_m, 0) + " m", true);
      SectionTick(focus->end_m, focus->id + " end" + end_extra + " " + FormatNumber(focus->end_m, 0) + " m",
                  true);
    }
  }

  void ScaleBarAndNorth() {
    const double len_m = ScaleBarLength(220.0 / w2p_.px_per_m);
    const int len_px = static_cast<int>(std::lround(len_m * w2p_.px_per_m));
    const int x0 = map_.x + 28, y0 = map_.y + map_.height - 34;
    const int label_w = TextSize(FormatNumber(len_m, 0) + " m", text::kSmall).width;
    const cv::Rect back(x0 - 12, y0 - 44, len_px + label_w / 2 + 24 + 60, 64);
    scale_bar_ = back;
    FillRectBlended(img_, back, palette::kWhite, 0.8);
    const int half = len_px / 2;
    cv::rectangle(img_, cv::Rect(x0, y0, half, 8), palette::kText, cv::FILLED);
    cv::rectangle(img_, cv::Rect(x0 + half, y0, len_px - half, 8), palette::kWhite, cv::FILLED);
    cv::rectangle(img_, cv::Rect(x0, y0, len_px, 8), palette::kText, 1);
    DrawText(img_, "0", {x0, y0 - 6}, text::kSmall, HAlign::kCenter, VAlign::kBottom, nullptr, 0);
    DrawText(img_, FormatNumber(len_m, len_m < 1 ? 1 : 0) + " m", {x0 + len_px, y0 - 6}, text::kSmall,
             HAlign::kCenter, VAlign::kBottom, nullptr, 0);
    // North arrow right of the bar.
    const int nx = x0 + len_px + label_w / 2 + 28;
    cv::arrowedLine(img_, {nx, y0 + 10}, {nx, y0 - 26}, palette::kText, 2, cv::LINE_AA, 0, 0.35);
    DrawText(img_, "N", {nx + 8, y0 - 16}, text::kSmall, HAlign::kLeft, VAlign::kMiddle, nullptr, 0);
  }

  cv::Rect Legend() {
    struct Item {
      std::string label;
      cv::Scalar color;
      enum Kind { kDashed, kLine, kBox, kArrow, kMarker } kind;
    };
    std::vector<Item> items;
    if (!scene_.reference.Empty()) items.push_back({"reference", palette::kReference, Item::kDashed});
    for (const auto& m : scene_.modes) items.push_back({ModeLabel(m.mode), ModeColor(m.mode), Item::kLine});
    // Only what can be seen in this view.
    if (std::any_of(traffic_.begin(), traffic_.end(),
                    [&](const Footprint* f) { return !f->ego && InView(Corners(*f)); })) {
      items.push_back({scene_.traffic_mode.empty() ? "background vehicle"
                                                   : "vehicles as " + scene_.traffic_mode + " passed",
                       palette::kTraffic, Item::kBox});
    }
    if (std::any_of(scene_.friction.begin(), scene_.friction.end(),
                    [&](const FrictionPatch& f) { return InView(f.polygon); })) {
      items.push_back({"low-friction patch", palette::kFrictionFill, Item::kBox});
    }
    if (std::any_of(scene_.wind.begin(), scene_.wind.end(),
                    [&](const WindZone& w) { return InView(w.polygon); })) {
      items.push_back({"wind", palette::kWind, Item::kArrow});
    }
    if (std::any_of(scene_.events.begin(), scene_.events.end(),
                    [&](const Event& e) { return InMap(w2p_.ToPixel(Vector2d(e.x, e.y))); })) {
      items.push_back({"event", palette::kEvent, Item::kMarker});
    }
    if (items.empty()) return {};
    constexpr int kRowPx = 30, kSwatchPx = 40, kPadPx = 12;
    int text_w = 0;
    for (const auto& it : items) text_w = std::max(text_w, TextSize(it.label, text::kNormal).width);
    const cv::Size size(kPadPx * 3 + kSwatchPx + text_w,
                        kPadPx * 2 + kRowPx * static_cast<int>(items.size()));
    // The map corner with the least drawn on it (fewest pixels differing from the ground).
    constexpr int kInsetPx = 16;
    const std::array<cv::Point, 4> corners = {
        cv::Point(map_.x + map_.width - kInsetPx - size.width, map_.y + kInsetPx),
        cv::Point(map_.x + kInsetPx, map_.y + kInsetPx),
        cv::Point(map_.x + map_.width - kInsetPx - size.width, map_.y + map_.height - kInsetPx - size.height),
        cv::Point(map_.x + kInsetPx, map_.y + map_.height - kInsetPx - size.height)};
    cv::Rect best;
    double best_ink = std::numeric_limits<double>::infinity();
    for (const auto& c : corners) {
      const cv::Rect r(c, size);
      const double ink = placer_.Ink(r);
      if (ink < best_ink) {
        best_ink = ink;
        best = r;
      }
    }
    placer_.Reserve(best);
    FillRectBlended(img_, best, palette::kWhite, 0.88);
    cv::rectangle(img_, best, palette::kTextMuted, 1);
    int y = best.y + kPadPx + kRowPx / 2;
    for (const auto& it : items) {
      const int x = best.x + kPadPx;
      const cv::Point a(x, y), b(x + kSwatchPx, y);
      switch (it.kind) {
        case Item::kDashed:
          DrawDashedPolyline(img_, {Vector2d(a.x, a.y), Vector2d(b.x, b.y)}, it.color, 3, 14, 8);
          break;
        case Item::kLine:
          cv::line(img_, a, b, it.color, 4, cv::LINE_AA);
          break;
        case Item::kBox:
          cv::rectangle(img_, cv::Rect(x + 4, y - 8, kSwatchPx - 8, 16), it.color, cv::FILLED);
          cv::rectangle(img_, cv::Rect(x + 4, y - 8, kSwatchPx - 8, 16), palette::kTextMuted, 1);
          break;
        case Item::kArrow:
          cv::arrowedLine(img_, a, b, it.color, 2, cv::LINE_AA, 0, 0.3);
          break;
        case Item::kMarker:
          cv::circle(img_, {x + kSwatchPx / 2, y}, 9, it.color, cv::FILLED, cv::LINE_AA);
          cv::circle(img_, {x + kSwatchPx / 2, y}, 9, palette::kText, 2, cv::LINE_AA);
          break;
      }
      DrawText(img_, it.label, {x + kSwatchPx + kPadPx, y}, text::kNormal, HAlign::kLeft, VAlign::kMiddle,
               nullptr, 0);
      y += kRowPx;
    }
    return best;
  }

 private:
  const Scene& scene_;
  const OverlayOptions& o_;
  cv::Mat& img_;
  WorldToPixel w2p_;
  cv::Rect map_;
  Bounds view_;
  LabelPlacer placer_;
  std::vector<const Footprint*> traffic_;  // SelectTraffic
  std::vector<double> instants_;           // snapshot times drawn (traffic mode set)
  struct EventCluster {
    Vector2d p;
    std::vector<const Event*> members;
  };
  std::vector<EventCluster> clusters_;
  std::vector<std::vector<Vector2d>> wind_anchors_;
  std::vector<int> wind_spacing_;
  struct Tick {
    Vector2d p, n_px;
    double half;
    std::string label;
    bool strong;
  };
  std::vector<Tick> ticks_;
  cv::Rect scale_bar_;
};

}  // namespace

cv::Size OverlaySize(const Bounds& padded_view, const OverlayOptions& o) {
  if (o.height_px > 0) return {o.width_px, o.height_px};
  double aspect = 0.6;
  if (padded_view.Valid() && padded_view.Width() > 0) aspect = padded_view.Height() / padded_view.Width();
  aspect = std::clamp(aspect, 0.5, 0.9);
  return {o.width_px, o.title_band_px + static_cast<int>(std::lround(aspect * o.width_px))};
}

Bounds OverallView(const Scene& scene, const OverlayOptions& o) {
  Bounds b;
  for (const auto& s : scene.reference.Samples()) b.Extend(Vector2d(s.x, s.y));
  for (const auto& m : scene.modes) b.Extend(PolylineBounds(TracePoints(m)));
  if (!b.Valid()) {
    for (const auto& l : scene.lanes) b.Extend(PolylineBounds(l.shape));
  }
  PadView(b, o, o.margin_min_m);
  return b;
}

Bounds SectionView(const Scene& scene, const SectionMark& sec, const OverlayOptions& o) {
  const double lo = std::min(sec.start_m, sec.end_m) - o.section_margin_m;
  const double hi = std::max(sec.start_m, sec.end_m) + o.section_margin_m;
  Bounds b;
  const double length = scene.reference.Length();
  if (!scene.reference.Empty() && hi >= 0 && lo <= length) {
    for (const auto& s : scene.reference.Samples()) {
      if (s.s >= lo && s.s <= hi) b.Extend(Vector2d(s.x, s.y));
    }
    for (double s : {std::max(lo, 0.0), std::min(hi, length)}) {  // exact ends, between samples
      const teleop::PathSample p = scene.reference.At(s);
      b.Extend(Vector2d(p.x, p.y));
    }
  }
  for (const auto& m : scene.modes) {
    const std::size_t n = std::min({m.s_m.size(), m.x_m.size(), m.y_m.size()});
    for (std::size_t i = 0; i < n; ++i) {
      if (m.s_m[i] >= lo && m.s_m[i] <= hi) b.Extend(Vector2d(m.x_m[i], m.y_m[i]));
    }
  }
  if (!b.Valid()) return OverallView(scene, o);  // section not on the reference: show everything
  // Sections are short: pad by a fraction of the view, at least a lane and a half.
  PadView(b, o, 5.0);
  return b;
}

cv::Mat DrawOverlay(const Scene& scene, const Bounds& view, const std::string& title,
                    const SectionMark* focus, const OverlayOptions& o, OverlayResult* result) {
  const cv::Size size = OverlaySize(view, o);
  cv::Mat img(size, CV_8UC3, palette::kBackground);
  const cv::Rect map(0, o.title_band_px, size.width, std::max(size.height - o.title_band_px, 1));
  const WorldToPixel w2p = WorldToPixel::FitToBounds(view, map);

  OverlayPainter painter(scene, o, img, w2p, map);
  // Wind zones under the road, then a light wash of the zone over the asphalt so the road
  // reads as inside it, then the arrows beside the road (never over the driven paths).
  painter.Wind();
  painter.Lanes();
  painter.WindWash();
  painter.WindArrows();
  painter.Friction();
  painter.SelectTraffic();
  painter.Traffic();
  painter.Paths();
  painter.Reference();
  painter.Events();
  painter.Sections(focus);
  painter.ScaleBarAndNorth();
  painter.BuildPlacer();
  const cv::Rect legend = painter.Legend();
  painter.SectionLabels();
  painter.FrictionLabels();
  painter.WindLabels();
  painter.EventLabels();
  painter.TrafficLabels();

  // Title band.
  cv::rectangle(img, cv::Rect(0, 0, size.width, o.title_band_px), palette::kWhite, cv::FILLED);
  cv::line(img, {0, o.title_band_px - 1}, {size.width - 1, o.title_band_px - 1}, palette::kGrid, 1);
  const cv::Rect title_box = DrawText(img, title, {20, o.title_band_px / 2}, text::kTitle, HAlign::kLeft,
                                      VAlign::kMiddle, nullptr, 0);
  TextStyle muted = text::kSmall;
  muted.color = palette::kTextMuted;
  const std::string note = "north up, equal scale, 1 px = " + FormatNumber(1.0 / w2p.px_per_m, 2) + " m";
  if (title_box.br().x + 40 + TextSize(note, muted).width < size.width - 20) {
    DrawText(img, note, {size.width - 20, o.title_band_px / 2}, muted, HAlign::kRight, VAlign::kMiddle,
             nullptr, 0);
  }

  if (result != nullptr) *result = {w2p, size, legend};
  return img;
}

OverlayResult RenderOverlayAll(const Scene& scene, const std::string& png_path, const OverlayOptions& o) {
  OverlayResult r;
  const std::string title = scene.title.empty() ? "All sections" : scene.title + " - all sections";
  WritePng(DrawOverlay(scene, OverallView(scene, o), title, nullptr, o, &r), png_path);
  return r;
}

OverlayResult RenderOverlaySection(const Scene& scene, const SectionMark& sec, const std::string& png_path,
                                   const OverlayOptions& o) {
  OverlayResult r;
  std::string title = "Section " + sec.id + (sec.name.empty() ? "" : ": " + sec.name) + " (" +
                      FormatNumber(sec.start_m, 0) + "-" + FormatNumber(sec.end_m, 0) + " m)";
  if (!scene.title.empty()) title = scene.title + " - " + title;
  WritePng(DrawOverlay(scene, SectionView(scene, sec, o), title, &sec, o, &r), png_path);
  return r;
}

std::string OverlayFileName(const SectionMark& section) {
  std::string id;
  for (char c : section.id) {
    const bool ok = std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
    id += ok ? c : '_';
  }
  return "overlay_" + (id.empty() ? std::string("section") : id) + ".png";
}

}  // namespace teleopsim::render
