#include "kecra/render/image_io.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "kecra/core/error.hpp"
#include "kecra/render/renderer.hpp"

namespace kecra::render {
namespace {

void WriteImage(const std::filesystem::path& path, const cv::Mat& image) {
  const auto folder = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  if (!std::filesystem::is_directory(folder)) {
    throw InputError("cannot write '" + path.string() + "': folder '" + folder.string() +
                     "' does not exist");
  }
  bool ok = false;
  try {
    ok = cv::imwrite(path.string(), image);
  } catch (const cv::Exception& e) {
    throw InputError("cannot write '" + path.string() + "': " + e.what());
  }
  if (!ok) {
    throw InputError("cannot write '" + path.string() +
                     "': unknown image extension or no permission (use .png)");
  }
}

}  // namespace

void WriteRgb(const std::filesystem::path& path, const cv::Mat& rgb) {
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  WriteImage(path, bgr);
}

void WriteDepthMillimetres(const std::filesystem::path& path, const cv::Mat& depth, double zfar) {
  cv::Mat mm(depth.size(), CV_16UC1);
  for (int r = 0; r < depth.rows; ++r) {
    for (int c = 0; c < depth.cols; ++c) {
      const float d = depth.at<float>(r, c);
      const double value = (d >= zfar * 0.999 || !(d > 0)) ? 0.0 : d * 1000.0;
      mm.at<std::uint16_t>(r, c) = static_cast<std::uint16_t>(value > 65535.0 ? 0.0 : value + 0.5);
    }
  }
  WriteImage(path, mm);
}

void WriteLabels(const std::filesystem::path& path, const cv::Mat& labels) {
  cv::Mat out(labels.size(), CV_16UC1);
  for (int r = 0; r < labels.rows; ++r) {
    for (int c = 0; c < labels.cols; ++c) {
      const int label = labels.at<int>(r, c);
      int value = 0;
      if (label >= 0) value = 10 + label;
      else if (label == kLabelTable) value = 1;
      else if (label == kLabelRobot) value = 2;
      out.at<std::uint16_t>(r, c) = static_cast<std::uint16_t>(value);
    }
  }
  WriteImage(path, out);
}

}  // namespace kecra::render
