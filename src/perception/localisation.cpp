#include "kecra/perception/localisation.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "kecra/core/units.hpp"

namespace kecra::perception {
namespace {

constexpr double kTopPercentile = 0.97;
constexpr double kBottomPercentile = 0.01;
constexpr double kLitPercentile = 0.7;    // colour from the brightest 30 % of the mask (the lit top face)
constexpr double kWidenPixels = 0.25;     // footprint widening, in pixel footprints
constexpr double kSnapToTableM = 0.012;   // a bottom this close to the table rests on it
constexpr double kStackGapM = 0.015;      // a candidate whose bottom is this close to another's top sits on it

double Percentile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  const size_t k = std::min(values.size() - 1, static_cast<size_t>(q * (values.size() - 1) + 0.5));
  std::nth_element(values.begin(), values.begin() + static_cast<long>(k), values.end());
  return values[k];
}

struct Footprint {
  std::vector<cv::Point2f> points;  // projected onto the table plane, in (e1, e2), mm
  double pixel_m = 0.0;             // median metric size of one pixel at the candidate's depth
};

}  // namespace

Vec3 PointInBase(const sim::SceneModel& scene, sim::ArmSide side, const Vec3& world_point) {
  return scene.arm(side).world_from_base.inverse() * world_point;
}

std::vector<CandidateMeasurement> MeasureCandidates(const render::Frame& frame,
                                                    const SegmentationResult& segmentation) {
  std::vector<CandidateMeasurement> out(segmentation.candidates.size());
  if (!segmentation.table || segmentation.candidates.empty()) return out;
  const TablePlane& plane = *segmentation.table;
  const Vec3 n = plane.normal;
  const Vec3 e1 = (Vec3::UnitX() - n * n.x()).normalized();
  const Vec3 e2 = n.cross(e1);
  const int w = frame.depth.cols;
  const size_t count = segmentation.candidates.size();

  // Heights, footprint points and colour of each candidate on its own.
  std::vector<Footprint> footprints(count);
  for (size_t i = 0; i < count; ++i) {
    const Candidate& cand = segmentation.candidates[i];
    CandidateMeasurement& m = out[i];
    m.pixels = static_cast<int>(cand.pixels.size());
    std::vector<double> hs, depths, ls, as, bs;
    hs.reserve(cand.pixels.size());
    for (int idx : cand.pixels) {
      const int u = idx % w, v = idx / w;
      const Vec3 world = frame.camera.Unproject(u + 0.5, v + 0.5, frame.depth.at<float>(v, u));
      const double ht = segmentation.heights.at<float>(v, u);
      hs.push_back(ht);
      depths.push_back(frame.depth.at<float>(v, u));
      const Vec3 q = world - n * ht;
      footprints[i].points.emplace_back(static_cast<float>(e1.dot(q) * 1000.0), static_cast<float>(e2.dot(q) * 1000.0));
      const cv::Vec3b& c = frame.rgb.at<cv::Vec3b>(v, u);
      const Lab lab = SrgbToLab(c[0], c[1], c[2]);
      ls.push_back(lab[0]);
      as.push_back(lab[1]);
      bs.push_back(lab[2]);
    }
    footprints[i].pixel_m = Percentile(depths, 0.5) / frame.camera.fx;
    const double top = Percentile(hs, kTopPercentile);
    double bottom = Percentile(hs, kBottomPercentile);
    if (bottom < kSnapToTableM) bottom = 0.0;
    m.bottom_m = bottom;
    m.size.z() = std::max(0.0, top - bottom);
    const double lit = Percentile(ls, kLitPercentile);
    std::vector<double> lit_l, lit_a, lit_b;
    for (size_t k = 0; k < ls.size(); ++k) {
      if (ls[k] < lit) continue;
      lit_l.push_back(ls[k]);
      lit_a.push_back(as[k]);
      lit_b.push_back(bs[k]);
    }
    m.colour = {Percentile(lit_l, 0.5), Percentile(lit_a, 0.5), Percentile(lit_b, 0.5)};
  }
  // A cluster whose foot is hidden behind a nearer object: its lowest candidate rests on the table.
  for (size_t i = 0; i < count; ++i) {
    const Candidate& cand = segmentation.candidates[i];
    if (!cand.bottom_occluded || out[i].bottom_m == 0.0) continue;
    bool lowest = true;
    for (size_t j = 0; j < count; ++j) {
      if (j != i && segmentation.candidates[j].cluster == cand.cluster && out[j].bottom_m < out[i].bottom_m) lowest = false;
    }
    if (lowest) {
      out[i].size.z() += out[i].bottom_m;
      out[i].bottom_m = 0.0;
    }
  }

  // Footprint rectangle; a candidate with others stacked on it also takes their footprints (its own
  // top face is hidden under them).
  for (size_t i = 0; i < count; ++i) {
    CandidateMeasurement& m = out[i];
    const double top_i = m.bottom_m + m.size.z();
    std::vector<cv::Point2f> pts = footprints[i].points;
    for (size_t j = 0; j < count; ++j) {
      if (j == i || segmentation.candidates[j].cluster != segmentation.candidates[i].cluster) continue;
      if (out[j].bottom_m > m.bottom_m + kStackGapM && std::abs(out[j].bottom_m - top_i) < kStackGapM) {
        pts.insert(pts.end(), footprints[j].points.begin(), footprints[j].points.end());
      }
    }
    const cv::RotatedRect rect = cv::minAreaRect(pts);
    std::vector<cv::Point2f> hull;
    cv::convexHull(pts, hull);
    const double rect_area = static_cast<double>(rect.size.width) * rect.size.height;
    m.roundness = rect_area > 1e-6 ? std::min(1.0, cv::contourArea(hull) / rect_area) : 1.0;
    // Pixel centres stop inside the object's outline; widen by a fraction of a pixel (measured).
    const double widen_mm = kWidenPixels * footprints[i].pixel_m * 1000.0;
    double a = rect.size.width + widen_mm, b = rect.size.height + widen_mm;
    double angle = Radians(rect.angle);  // direction of the `width` side
    if (b > a) {
      std::swap(a, b);
      angle += kPi / 2.0;
    }
    angle = std::fmod(angle, kPi);
    if (angle < 0) angle += kPi;
    m.size.x() = a / 1000.0;
    m.size.y() = b / 1000.0;
    // Yaw in the world: angle of e1·cos + e2·sin measured from world x.
    const Vec3 axis = e1 * std::cos(angle) + e2 * std::sin(angle);
    double yaw = std::atan2(axis.y(), axis.x());
    if (yaw < 0) yaw += kPi;
    if (yaw >= kPi) yaw -= kPi;
    m.yaw = yaw;
    const double centre_height = m.bottom_m + m.size.z() / 2.0;
    m.centre = e1 * (rect.center.x / 1000.0) + e2 * (rect.center.y / 1000.0) - n * plane.offset + n * centre_height;
  }
  return out;
}

}  // namespace kecra::perception
