// An overlay image for people: candidate masks tinted, matched objects outlined with name and score.
#pragma once

#include <opencv2/core.hpp>

#include "kecra/perception/pipeline.hpp"

namespace kecra::perception {

// The frame's RGB (CV_8UC3, R-G-B) with every candidate tinted, matched candidates boxed and
// labelled "name 0.98", unmatched candidates labelled with their index.
cv::Mat DrawOverlay(const render::Frame& frame, const PerceptionResult& result);

}  // namespace kecra::perception
