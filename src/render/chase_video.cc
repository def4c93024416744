#include "src/render/chase_video.h"

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "common/errors.h"
#include "common/sim_time.h"
#include "common/units.h"
#include "src/render/canvas.h"
#include "src/render/chase_camera.h"
#include "src/render/style.h"

namespace teleopsim::render {
namespace {

// One half: the street as `frame` shows it, the camera behind its ego pose, and its signal.
void DrawStreet(cv::Mat& img, const std::vector<LaneShape>& lanes, const teleop::StateFrame& frame,
                const ChaseOptions& o) {
  const ChaseCamera cam(frame.x, frame.y, frame.yaw, o, img.size());
  DrawChaseStreet(img, cam, lanes, frame, o, LaneMarkings::kOutline);
  DrawSignalBadge(img, frame.street);
}

}  // namespace

cv::Mat DrawChaseFrame(const std::vector<LaneShape>& lanes, const ViewFrame& f, const ChaseOptions& o) {
  cv::Mat img(o.height_px, 2 * o.half_width_px, CV_8UC3, palette::kWhite);
  cv::Mat left = img(cv::Rect(0, 0, o.half_width_px, o.height_px));
  cv::Mat right = img(cv::Rect(o.half_width_px, 0, o.half_width_px, o.height_px));
  DrawStreet(left, lanes, f.truth, o);
  const std::string mode = o.mode.empty() ? std::string() : o.mode + ", ";
  DrawText(left,
           mode + "true street  t = " + FormatNumber(f.t_s, 1) + " s  " +
               FormatNumber(MpsToKmh(f.truth.speed), 1) + " km/h (cmd " +
               FormatNumber(MpsToKmh(f.cmd_speed_mps), 1) + ")",
           {10, o.height_px - 12}, text::kSmall, HAlign::kLeft, VAlign::kBottom, &palette::kWhite, 3);
  if (f.station) {
    DrawStreet(right, lanes, *f.station, o);
    const double age_ms = 1e3 * (f.t_s - ToSeconds(f.station->capture_time));
    DrawText(right,
             "operator's view  frame age " + FormatNumber(age_ms, 0) + " ms  " +
                 FormatNumber(MpsToKmh(f.station->speed), 1) + " km/h",
             {10, o.height_px - 12}, text::kSmall, HAlign::kLeft, VAlign::kBottom, &palette::kWhite, 3);
  } else {
    right.setTo(cv::Scalar(60, 60, 60));
    TextStyle st = text::kLabel;
    st.color = palette::kWhite;
    DrawText(right, "operator's view: no frame yet", {o.half_width_px / 2, o.height_px / 2}, st,
             HAlign::kCenter, VAlign::kMiddle, nullptr, 0);
  }
  cv::line(img, {o.half_width_px, 0}, {o.half_width_px, o.height_px - 1}, palette::kText, 2);
  return img;
}

void WriteChaseVideo(const std::vector<LaneShape>& lanes, const std::vector<ViewFrame>& frames,
                     const ChaseOptions& o, const std::string& path) {
  const cv::Size size(2 * o.half_width_px, o.height_px);
  cv::VideoWriter writer(path, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), o.fps, size);
  if (!writer.isOpened()) throw InputError(path, "", "cannot write video (OpenCV VideoWriter, mp4v)");
  for (const auto& f : frames) writer.write(DrawChaseFrame(lanes, f, o));
  writer.release();
}

}  // namespace teleopsim::render
