#pragma once
// A reference the car can follow, made from the route's lane centre line on real
// (OSM-imported) SUMO networks: SUMO lane and junction-internal-lane shapes concatenated are
// kinked at every lane join and turn more sharply at junctions than the car can (minimum
// turning radius L / tan(25 deg) = 6.5 m). SmoothInTube bends the centre line, inside a tube
// of given half-width around it, into a curve whose curvature is continuous and stays under a
// bound where the tube leaves room for it. Pure geometry (Eigen only, no SUMO); method and
// measured figures in docs/networks.md, "Smoothing the reference on real networks".
//
// Method. The output is a uniform cubic B-spline whose control points ("knots", every
// ~knot_spacing_m) are placed to minimise
//     sum over joints of dist(curve, centre)^2                    (stay on the lane centre)
//   + kink_smoothing_m^6 * sum (d kappa / ds)^2                    (no kinks: curvature smooth)
//   + w_kappa * sum (|kappa| - bound)_+^2                          (curvature bound, soft)
//   + w_tube * sum over joints and span midpoints (dist - tube)_+^2 (tube, w_tube >> w_kappa)
// with the end points and end headings fixed. The curve's curvature at a joint is that of its
// control polygon there, (c x D) / |c|^3 with c the central and D the second difference, so
// the bound holds on the curve and not only at the knots. Start: the centre line resampled
// and smoothed by the first two terms alone (one banded solve per coordinate). Then, only in
// windows around the knots near a bound (and at the two ends), sequential quadratic
// programming: each pass linearises distance (at the closest centre-line point) and curvature
// (first variation under normal moves) and solves the banded quadratic programme with a
// primal-dual interior-point method; a step is kept when it lowers the true objective. The
// sampled curve is finally checked against the tube (any excess tightens the tube there and
// the window is solved again). Deterministic: fixed operations, no threads, no randomness.
#include <Eigen/Core>
#include <vector>

#include "teleop/path.h"

namespace teleopsim::teleop {

struct TubeSmoothing {
  // Max distance of the smoothed path from the input centre line [m]. About half of
  // (lane width - car width) keeps the car inside its lane: (3.2 - 1.8) / 2 = 0.7 m on a
  // 3.2 m lane; 0.5 m leaves 0.2 m for tracking error. A hard limit: never exceeded.
  double tube_m = 0.5;
  // Curvature bound [1/m]: the caller passes 1 / (R_min * margin), e.g. 1 / (6.5 m * 1.08).
  // Soft: met wherever the tube leaves room for it, otherwise approached as closely as the
  // tube allows (MeasureReference reports what came out).
  double max_curvature = 1.0 / 7.0;
  // Output sample spacing [m], as ReferencePath::FromPolyline's `spacing` (samples are at
  // most this far apart).
  double spacing_m = 0.25;
  // Knot spacing [m]. The curve passes h^2 kappa / 6 inside its knots and needs several knots
  // per radius of curvature: 0.5 m resolves the 4-5 m radii of OSM junction lanes; cost is
  // proportional to 1 / knot_spacing_m.
  double knot_spacing_m = 0.5;
  // Length scale of the smoothing of kinks [m]: a kink's heading change is spread over a few
  // times this length and the curvature rate is kept near (curvature change) / (this
  // length); a constant-curvature arc is left alone. 2.5 m: curvature rate at most
  // 0.03 1/m^2 at the OSM junction turns measured (docs/networks.md), a 10 deg lane-join kink
  // moves the path by ~5 cm.
  double kink_smoothing_m = 2.5;
  // Passes (quadratic programmes) per window at most; a window normally converges (no knot
  // moves by more than 1 mm) in 2-6 passes, a corner the tube makes infeasible in 10-20.
  int max_iterations = 50;
};

struct ReferenceQuality {
  double max_curvature = 0;         // max |kappa| over the samples [1/m]
  double max_curvature_jump = 0;    // max |kappa_{i+1} - kappa_i| between consecutive samples [1/m]
  double max_curvature_rate = 0;    // max |kappa_{i+1} - kappa_i| / (s_{i+1} - s_i) [1/m^2]
  double max_offset_m = 0;          // max distance of the samples from the input centre line [m]
  double max_heading_jump_rad = 0;  // max |heading_{i+1} - heading_i| (wrapped) [rad]
  double length_m = 0;              // reference length [m]
  double s_at_max_curvature = 0;    // s of the sample with max |kappa| [m]
  double s_at_max_offset = 0;       // s of the sample with max offset [m]
};

// Smooths a (possibly kinked, unevenly sampled) centre line so that curvature stays under
// max_curvature where the tube allows it, curvature is continuous (no jumps at kinks), and no
// sample leaves the tube around the input. End points and end headings (those of the first
// and last input segments) kept. Consecutive duplicate points are dropped; fewer than two
// distinct points give an empty path, a line shorter than 1 m comes back as
// ReferencePath::FromPolyline(centre, spacing_m). Heading and curvature of the samples are
// the curve's own (ReferencePath::FromSamples), not finite differences. Deterministic: the
// same input gives bit-identical output.
ReferencePath SmoothInTube(const std::vector<Eigen::Vector2d>& centre, const TubeSmoothing& p = {});

// Measures a reference against the centre line it came from. The offset of a sample is its
// distance to the centre polyline, searched within 20 m of arc length (plus the step along
// the reference) around where the previous sample matched, the first sample over the whole
// line; so a route that passes close to itself is measured against the part it came from.
ReferenceQuality MeasureReference(const ReferencePath& ref, const std::vector<Eigen::Vector2d>& centre);

}  // namespace teleopsim::teleop
