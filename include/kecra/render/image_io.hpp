// Writing rendered images to files.
#pragma once

#include <filesystem>
#include <opencv2/core.hpp>

namespace kecra::render {

// Writes an R-G-B image (CV_8UC3) as PNG/JPEG by extension. Throws InputError naming the path
// when the folder is missing or the file cannot be written.
void WriteRgb(const std::filesystem::path& path, const cv::Mat& rgb);
// Writes metric depth (CV_32FC1, m) as a 16-bit PNG in millimetres (0 = no return or > 65.5 m).
void WriteDepthMillimetres(const std::filesystem::path& path, const cv::Mat& depth, double zfar);
// Writes a label image (CV_32SC1) as a 16-bit PNG: 0 background, 1 table, 2 robot, 10 + object index.
void WriteLabels(const std::filesystem::path& path, const cv::Mat& labels);

}  // namespace kecra::render
