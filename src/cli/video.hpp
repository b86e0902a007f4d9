// Recording the scene camera during execution (private to the command line).
#pragma once

#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <sstream>

#include "kecra/core/error.hpp"
#include "kecra/render/image_io.hpp"
#include "kecra/render/renderer.hpp"

namespace kecra::cli {

namespace fs = std::filesystem;

// Writes rendered frames to a video file, or to numbered PNGs beside it when no codec opens.
class Recorder {
 public:
  Recorder(const sim::SceneModel& scene, const fs::path& path, int width, int height, double fps)
      : path_(path), renderer_(render::Renderer::Create(scene, {width, height})) {
    const fs::path folder = path.has_parent_path() ? path.parent_path() : fs::path(".");
    if (!fs::is_directory(folder)) throw InputError("cannot write video '" + path.string() + "': no folder " + folder.string());
    writer_.open(path.string(), cv::VideoWriter::fourcc('m', 'p', '4', 'v'), fps, cv::Size(width, height));
    if (!writer_.isOpened()) {
      frames_folder_ = path;
      frames_folder_.replace_extension();
      frames_folder_ += "_frames";
      fs::create_directories(frames_folder_);
      std::cerr << "kecra: no video codec for " << path << "; writing PNG frames to " << frames_folder_ << "\n";
    }
  }
  void Record(const sim::SceneState& state) {
    const render::Frame frame = renderer_->Render(state);
    if (writer_.isOpened()) {
      cv::Mat bgr;
      cv::cvtColor(frame.rgb, bgr, cv::COLOR_RGB2BGR);
      writer_.write(bgr);
    } else {
      std::ostringstream name;
      name << "frame_" << std::setw(5) << std::setfill('0') << count_ << ".png";
      render::WriteRgb(frames_folder_ / name.str(), frame.rgb);
    }
    ++count_;
  }
  int count() const { return count_; }
  std::string destination() const { return writer_.isOpened() ? path_.string() : frames_folder_.string(); }

 private:
  fs::path path_, frames_folder_;
  std::unique_ptr<render::Renderer> renderer_;
  cv::VideoWriter writer_;
  int count_ = 0;
};

}  // namespace kecra::cli
