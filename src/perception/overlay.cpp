#include "kecra/perception/overlay.hpp"

#include <cstdio>
#include <opencv2/imgproc.hpp>

namespace kecra::perception {

cv::Mat DrawOverlay(const render::Frame& frame, const PerceptionResult& result) {
  cv::Mat out = frame.rgb.clone();
  if (out.empty()) return out;
  static const cv::Vec3b kPalette[] = {{255, 215, 0}, {0, 255, 255}, {255, 0, 255}, {0, 255, 0},
                                       {255, 128, 0}, {128, 0, 255}, {255, 255, 255}};
  const int w = out.cols;
  const auto& candidates = result.segmentation.candidates;
  for (size_t i = 0; i < candidates.size(); ++i) {
    const cv::Vec3b tint = kPalette[i % (sizeof(kPalette) / sizeof(kPalette[0]))];
    for (int idx : candidates[i].pixels) {
      cv::Vec3b& px = out.at<cv::Vec3b>(idx / w, idx % w);
      for (int c = 0; c < 3; ++c) px[c] = static_cast<uchar>((2 * px[c] + tint[c]) / 3);
    }
  }
  const double font = std::max(0.35, out.cols / 1600.0);
  for (size_t i = 0; i < candidates.size(); ++i) {
    const cv::Rect& box = candidates[i].box;
    std::string label = "#" + std::to_string(i);
    cv::Scalar colour(200, 200, 200);
    for (const PerceivedObject& object : result.objects) {
      if (object.candidate == static_cast<int>(i)) {
        char buf[96];
        std::snprintf(buf, sizeof(buf), "%s %.2f (cos %.2f)", object.name.c_str(), object.score, object.similarity);
        label = buf;
        colour = cv::Scalar(255, 255, 0);
        cv::rectangle(out, box, colour, 1);
      }
    }
    const cv::Point origin(box.x, std::max(10, box.y - 4));
    cv::putText(out, label, origin, cv::FONT_HERSHEY_SIMPLEX, font, cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
    cv::putText(out, label, origin, cv::FONT_HERSHEY_SIMPLEX, font, colour, 1, cv::LINE_AA);
  }
  return out;
}

}  // namespace kecra::perception
