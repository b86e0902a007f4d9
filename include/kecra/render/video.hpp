// Recording the scene camera during execution: rendered frames into a video file, or into
// numbered PNGs beside it when no codec opens.
#pragma once

#include <filesystem>
#include <string>

#include <opencv2/videoio.hpp>

#include "kecra/render/renderer.hpp"

namespace kecra::render {

class VideoRecorder {
 public:
  // Frames of `renderer` (which must outlive the recorder) at `fps` into `path`. Throws
  // InputError for a folder that does not exist or a frame rate that is not in (0, 240].
  VideoRecorder(Renderer& renderer, std::filesystem::path path, double fps);
  VideoRecorder(const VideoRecorder&) = delete;
  VideoRecorder& operator=(const VideoRecorder&) = delete;

  // Renders the world now and appends the frame.
  void Record(const sim::SceneState& state);
  // Finishes the file (also done by the destructor).
  void Close();
  int count() const { return count_; }
  // The video file, or the PNG folder when no codec opened.
  std::filesystem::path destination() const { return frames_folder_.empty() ? path_ : frames_folder_; }

 private:
  Renderer& renderer_;
  std::filesystem::path path_, frames_folder_;
  cv::VideoWriter writer_;
  int count_ = 0;
};

}  // namespace kecra::render
