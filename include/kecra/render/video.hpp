// Recording the scene camera during execution: rendered frames into an H.264 MP4 that browsers
// play (MPEG-4 Part 2 when no H.264 encoder opens, numbered PNGs beside the path when no codec
// opens at all), with an optional caption drawn in the top-left corner of every frame.
#pragma once

#include <filesystem>
#include <string>

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include "kecra/render/renderer.hpp"

namespace kecra::render {

class VideoRecorder {
 public:
  // Frames of `renderer` (which must outlive the recorder) at `fps` into `path`. Throws
  // InputError for a path that is a folder, a folder that does not exist, or a frame rate that
  // is not in (0, 240].
  VideoRecorder(Renderer& renderer, std::filesystem::path path, double fps);
  VideoRecorder(const VideoRecorder&) = delete;
  VideoRecorder& operator=(const VideoRecorder&) = delete;

  // The text drawn on the frames recorded from now on (empty: none), e.g. the trial's id.
  void SetCaption(std::string caption) { caption_ = std::move(caption); }
  // Renders the world now and appends the frame.
  void Record(const sim::SceneState& state);
  // Appends the image in the PNG file `png` (a checkpoint snapshot), scaled to the video's size,
  // for `seconds`, with the current caption; false (nothing appended) when it cannot be read.
  bool Still(const std::filesystem::path& png, double seconds);
  // Appends the last frame again for `seconds` with `caption` (e.g. "... goal_not_met"), so the
  // video ends on its verdict. Nothing when no frame was recorded.
  void Hold(double seconds, const std::string& caption);
  // Finishes the file (also done by the destructor).
  void Close();
  int count() const { return count_; }
  // The video file, or the PNG folder when no codec opened.
  std::filesystem::path destination() const { return frames_folder_.empty() ? path_ : frames_folder_; }
  // "h264", "mpeg4" or "png" (what the frames went into).
  const std::string& codec() const { return codec_; }

 private:
  void Append(const cv::Mat& rgb, const std::string& caption);

  Renderer& renderer_;
  std::filesystem::path path_, frames_folder_;
  double fps_;
  cv::VideoWriter writer_;
  std::string codec_;
  std::string caption_;
  cv::Mat last_rgb_;
  int count_ = 0;
};

}  // namespace kecra::render
