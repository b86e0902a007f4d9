#include "kecra/render/video.hpp"

#include <cmath>
#include <iomanip>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "kecra/core/error.hpp"
#include "kecra/core/log.hpp"
#include "kecra/render/image_io.hpp"

namespace kecra::render {

namespace fs = std::filesystem;

VideoRecorder::VideoRecorder(Renderer& renderer, fs::path path, double fps) : renderer_(renderer), path_(std::move(path)), fps_(fps) {
  if (!std::isfinite(fps) || fps <= 0.0 || fps > 240.0) {
    throw InputError("video frame rate " + std::to_string(fps) + " for '" + path_.string() + "'; expected a number in (0, 240]");
  }
  if (fs::is_directory(path_)) throw InputError("cannot write video '" + path_.string() + "': it is a folder; expected a file path such as run.mp4");
  const fs::path folder = path_.has_parent_path() ? path_.parent_path() : fs::path(".");
  if (!fs::is_directory(folder)) throw InputError("cannot write video '" + path_.string() + "': no folder " + folder.string());
  const auto& options = renderer_.options();
  const cv::Size size(options.width, options.height);
  // H.264 (what browsers play), else MPEG-4 Part 2, else PNG frames.
  for (const auto& [fourcc, name] : {std::pair{cv::VideoWriter::fourcc('a', 'v', 'c', '1'), "h264"},
                                     std::pair{cv::VideoWriter::fourcc('m', 'p', '4', 'v'), "mpeg4"}}) {
    if (writer_.open(path_.string(), fourcc, fps, size)) {
      codec_ = name;
      break;
    }
  }
  if (!writer_.isOpened()) {
    codec_ = "png";
    frames_folder_ = path_;
    frames_folder_.replace_extension();
    frames_folder_ += "_frames";
    fs::create_directories(frames_folder_);
    Log().warn("no video codec for {}; writing PNG frames to {}", path_.string(), frames_folder_.string());
  }
}

void VideoRecorder::Append(const cv::Mat& rgb, const std::string& caption) {
  cv::Mat frame = rgb.clone();
  if (!caption.empty()) {
    // Dark box, white text, top left; sized to the frame (0.4 of the font at 240 px high).
    const double scale = 0.4 * frame.rows / 240.0;
    const int thickness = std::max(1, frame.rows / 240);
    int baseline = 0;
    const cv::Size text = cv::getTextSize(caption, cv::FONT_HERSHEY_SIMPLEX, scale, thickness, &baseline);
    cv::rectangle(frame, cv::Point(0, 0), cv::Point(std::min(frame.cols, text.width + 8), text.height + baseline + 8), cv::Scalar(0, 0, 0),
                  cv::FILLED);
    cv::putText(frame, caption, cv::Point(4, text.height + 4), cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(255, 255, 255), thickness,
                cv::LINE_AA);
  }
  if (writer_.isOpened()) {
    cv::Mat bgr;
    cv::cvtColor(frame, bgr, cv::COLOR_RGB2BGR);
    writer_.write(bgr);
  } else {
    std::ostringstream name;
    name << "frame_" << std::setw(5) << std::setfill('0') << count_ << ".png";
    WriteRgb(frames_folder_ / name.str(), frame);
  }
  ++count_;
}

void VideoRecorder::Record(const sim::SceneState& state) {
  last_rgb_ = renderer_.Render(state).rgb;
  Append(last_rgb_, caption_);
}

bool VideoRecorder::Still(const std::filesystem::path& png, double seconds) {
  const cv::Mat bgr = cv::imread(png.string(), cv::IMREAD_COLOR);
  if (bgr.empty()) return false;
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  cv::resize(rgb, last_rgb_, cv::Size(renderer_.options().width, renderer_.options().height), 0, 0, cv::INTER_AREA);
  const int frames = std::max(1, static_cast<int>(std::lround(seconds * fps_)));
  for (int i = 0; i < frames; ++i) Append(last_rgb_, caption_);
  return true;
}

void VideoRecorder::Hold(double seconds, const std::string& caption) {
  if (last_rgb_.empty()) return;
  const int frames = std::max(1, static_cast<int>(std::lround(seconds * fps_)));
  for (int i = 0; i < frames; ++i) Append(last_rgb_, caption);
}

void VideoRecorder::Close() {
  if (writer_.isOpened()) writer_.release();
}

}  // namespace kecra::render
