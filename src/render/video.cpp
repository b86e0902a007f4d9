#include "kecra/render/video.hpp"

#include <cmath>
#include <iomanip>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "kecra/core/error.hpp"
#include "kecra/core/log.hpp"
#include "kecra/render/image_io.hpp"

namespace kecra::render {

namespace fs = std::filesystem;

VideoRecorder::VideoRecorder(Renderer& renderer, fs::path path, double fps) : renderer_(renderer), path_(std::move(path)) {
  if (!std::isfinite(fps) || fps <= 0.0 || fps > 240.0) {
    throw InputError("video frame rate " + std::to_string(fps) + " for '" + path_.string() + "'; expected a number in (0, 240]");
  }
  const fs::path folder = path_.has_parent_path() ? path_.parent_path() : fs::path(".");
  if (!fs::is_directory(folder)) throw InputError("cannot write video '" + path_.string() + "': no folder " + folder.string());
  const auto& options = renderer_.options();
  writer_.open(path_.string(), cv::VideoWriter::fourcc('m', 'p', '4', 'v'), fps, cv::Size(options.width, options.height));
  if (!writer_.isOpened()) {
    frames_folder_ = path_;
    frames_folder_.replace_extension();
    frames_folder_ += "_frames";
    fs::create_directories(frames_folder_);
    Log().warn("no video codec for {}; writing PNG frames to {}", path_.string(), frames_folder_.string());
  }
}

void VideoRecorder::Record(const sim::SceneState& state) {
  const Frame frame = renderer_.Render(state);
  if (writer_.isOpened()) {
    cv::Mat bgr;
    cv::cvtColor(frame.rgb, bgr, cv::COLOR_RGB2BGR);
    writer_.write(bgr);
  } else {
    std::ostringstream name;
    name << "frame_" << std::setw(5) << std::setfill('0') << count_ << ".png";
    WriteRgb(frames_folder_ / name.str(), frame.rgb);
  }
  ++count_;
}

void VideoRecorder::Close() {
  if (writer_.isOpened()) writer_.release();
}

}  // namespace kecra::render
