#pragma once
// Bird's-eye overlays (issue 3 "Overlays"; paper Fig. 8 and its zoomed regions): the SUMO
// lanes to scale as asphalt with lane markings, friction patches shaded with their mu, wind
// zones with arrows and speed, background vehicles as semi-transparent footprints, every
// mode's driven path in its colour (style.h), the reference path dashed on top, events,
// section labels, a scale bar, a north arrow, a legend and a title.
//
// Inputs: a Scene (scene.h). Output: a PNG, width OverlayOptions::width_px, height either
// OverlayOptions::height_px or derived from the aspect ratio of the view (see OverlaySize).
// The view is, for RenderOverlayAll, the reference path and all driven paths; for
// RenderOverlaySection, the reference between start - section_margin_m and end +
// section_margin_m plus the driven samples whose s_m falls in that range. Both are padded
// by max(margin_min_m, margin_fraction x larger extent), then fitted at equal scale.
//
// Traffic: with Scene::traffic_mode empty every footprint in Scene::traffic is drawn. Else a
// view draws the street as it was when that mode's ego passed: of the trace's samples inside
// the view (times t_1 < ... < t_n), traffic_instants are taken evenly by index (first, middle,
// last for 3), each replaced by the nearest snapshot time in Scene::traffic (dropped if more
// than traffic_max_offset_s away), and only the footprints of those snapshot times are drawn,
// each instant's ego labelled "t = ... s". An ego that never entered the view: no traffic.
//
// Events: markers closer than 20 px (their diameter) merge into one marker at the first one,
// with one label counting them per mode and kind ("srpt: 17 collisions"), placed by the
// LabelPlacer like every other label.
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "src/render/scene.h"
#include "src/render/world_to_pixel.h"

namespace teleopsim::render {

struct OverlayOptions {
  int width_px = 1600;
  int height_px = 0;               // 0: from the view's aspect ratio (OverlaySize)
  int title_band_px = 64;          // white band at the top with the title
  double margin_fraction = 0.06;   // padding, fraction of the view's larger extent
  double margin_min_m = 8.0;       // padding at least this [m]
  double section_margin_m = 15.0;  // arc length shown before and after a section [m]
  int reference_thickness_px = 2;
  double reference_dash_on_px = 14, reference_dash_off_px = 8;
  // Lane markings (white, 0.15 m wide, dashes 3 m / gaps 6 m as on urban German roads) are
  // drawn once a lane is at least this wide on screen; below, only thin road edges.
  double markings_min_lane_px = 10.0;
  // Traffic (Scene::traffic_mode set): instants drawn per view, and how far the nearest
  // snapshot may be from an instant [s] (snapshots come every 0.5 s, src/sim/schedule.h).
  int traffic_instants = 3;
  double traffic_max_offset_s = 1.0;
};

struct OverlayResult {
  WorldToPixel world_to_pixel;  // where the world landed in the image
  cv::Size size;                // image size [px]
  cv::Rect legend_px;           // where the legend box was placed
};

// Image size for a view: width_px x (title_band_px + map height), the map height being
// width_px x aspect of the padded view, clamped to [0.5, 0.9] x width_px; or height_px.
cv::Size OverlaySize(const Bounds& padded_view, const OverlayOptions& options);

OverlayResult RenderOverlayAll(const Scene& scene, const std::string& png_path,
                               const OverlayOptions& options = {});
OverlayResult RenderOverlaySection(const Scene& scene, const SectionMark& section,
                                   const std::string& png_path, const OverlayOptions& options = {});

// The image itself (what the two functions above write). focus: the section to mark start
// and end of, or nullptr.
cv::Mat DrawOverlay(const Scene& scene, const Bounds& view, const std::string& title,
                    const SectionMark* focus, const OverlayOptions& options, OverlayResult* result = nullptr);

// The views the two Render functions use (padded), for callers and tests.
Bounds OverallView(const Scene& scene, const OverlayOptions& options = {});
Bounds SectionView(const Scene& scene, const SectionMark& section, const OverlayOptions& options = {});

// The label of events drawn as one marker: per mode in order of appearance, its kinds with
// counts ("srpt: 17 collisions, AEB activation; smith: collision"); events without a kind keep
// their label (" x3" when repeated).
std::string MergedEventLabel(const std::vector<const Event*>& events);

// "overlay_<id>.png", the id reduced to [A-Za-z0-9_-] (issue 3: DIR/overlay_<section>.png).
std::string OverlayFileName(const SectionMark& section);

}  // namespace teleopsim::render
