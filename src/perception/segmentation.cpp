#include "kecra/perception/segmentation.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>

#include "kecra/core/log.hpp"
#include "kecra/core/units.hpp"

namespace kecra::perception {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr int kMaxRansacSamples = 4000;

// Least-squares plane through points (centroid + smallest principal axis), normal pointing up.
bool FitPlane(const std::vector<Vec3>& pts, TablePlane* plane) {
  if (pts.size() < 3) return false;
  Vec3 centroid = Vec3::Zero();
  for (const Vec3& p : pts) centroid += p;
  centroid /= static_cast<double>(pts.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const Vec3& p : pts) cov += (p - centroid) * (p - centroid).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(cov);
  Vec3 n = solver.eigenvectors().col(0).normalized();
  if (n.z() < 0) n = -n;
  plane->normal = n;
  plane->offset = -n.dot(centroid);
  return true;
}

struct Cluster {
  std::vector<int> pixels;
};

// Percentile (q in [0, 1]) of values; reorders them.
double Percentile(std::vector<float>& values, double q) {
  if (values.empty()) return 0.0;
  const size_t k = std::min(values.size() - 1, static_cast<size_t>(q * (values.size() - 1) + 0.5));
  std::nth_element(values.begin(), values.begin() + static_cast<long>(k), values.end());
  return values[k];
}

}  // namespace

SegmentationResult SegmentFrame(const render::Frame& frame, const SegmentationOptions& o) {
  SegmentationResult result;
  const int w = frame.depth.cols, h = frame.depth.rows;
  if (frame.depth.empty() || frame.depth.type() != CV_32FC1) {
    result.message = "the frame has no metric depth image (CV_32FC1); cannot find the table";
    return result;
  }
  if (frame.rgb.empty() || frame.rgb.type() != CV_8UC3 || frame.rgb.size() != frame.depth.size()) {
    result.message = "the frame's RGB image is missing or does not match the depth image size " +
                     std::to_string(w) + "x" + std::to_string(h);
    return result;
  }
  const render::CameraModel& cam = frame.camera;
  if (!(cam.fx > 0 && cam.fy > 0) || cam.width != w || cam.height != h) {
    result.message = "the frame's camera model (" + std::to_string(cam.width) + "x" + std::to_string(cam.height) +
                     ", fx " + std::to_string(cam.fx) + ") does not describe its " + std::to_string(w) + "x" +
                     std::to_string(h) + " images";
    return result;
  }

  const auto t0 = std::chrono::steady_clock::now();
  auto ms_since = [&] { return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count(); };
  // Heights need the plane; first back-project on the fly (no per-pixel point image is stored:
  // the ray through pixel (u, v) at unit depth is row_start[v] + u * ray_step).
  result.heights = cv::Mat(h, w, CV_32FC1, cv::Scalar(kNaN));
  const Eigen::Matrix3d rot = cam.world_from_camera.linear();
  const Vec3 trans = cam.world_from_camera.translation();
  const float near_limit = static_cast<float>(cam.znear * 1.001), far_limit = static_cast<float>(cam.zfar * 0.999);
  const Vec3 ray_step = rot.col(0) / cam.fx;
  std::vector<Vec3> row_start(h);
  for (int v = 0; v < h; ++v) row_start[v] = rot * Vec3((0.5 - cam.cx) / cam.fx, (v + 0.5 - cam.cy) / cam.fy, 1.0);
  const float* all_depths = frame.depth.ptr<float>(0);
  auto depth_ok = [&](float d) { return d > near_limit && d < far_limit; };  // also rejects NaN
  auto point_at = [&](int idx) -> Vec3 {
    return trans + static_cast<double>(all_depths[idx]) * (row_start[idx / w] + (idx % w) * ray_step);
  };
  size_t valid_count = 0;
  for (int idx = 0; idx < w * h; ++idx) valid_count += depth_ok(all_depths[idx]);
  if (valid_count < 100) {
    result.message = "no table in view: only " + std::to_string(valid_count) + " of " + std::to_string(w * h) +
                     " pixels have a depth return";
    return result;
  }
  const double t_backproject = ms_since();
  // RANSAC over a fixed subsample of the valid pixels, with a local seeded RNG.
  const size_t stride = std::max<size_t>(1, valid_count / kMaxRansacSamples);
  std::vector<Vec3> samples;
  for (size_t idx = 0, seen = 0; idx < static_cast<size_t>(w) * h; ++idx) {
    if (!depth_ok(all_depths[idx])) continue;
    if (seen++ % stride == 0) samples.push_back(point_at(static_cast<int>(idx)));
  }
  std::mt19937_64 rng(o.seed);
  const double min_up = std::cos(Radians(o.max_table_tilt_deg));
  TablePlane best;
  int best_count = 0;
  for (int it = 0; it < o.ransac_iterations; ++it) {
    const Vec3& a = samples[rng() % samples.size()];
    const Vec3& b = samples[rng() % samples.size()];
    const Vec3& c = samples[rng() % samples.size()];
    Vec3 n = (b - a).cross(c - a);
    if (n.norm() < 1e-9) continue;
    n.normalize();
    if (n.z() < 0) n = -n;
    if (n.z() < min_up) continue;
    const double off = -n.dot(a);
    int count = 0;
    for (const Vec3& p : samples) count += std::abs(n.dot(p) + off) < o.plane_tolerance_m;
    if (count > best_count) {
      best_count = count;
      best.normal = n;
      best.offset = off;
    }
  }
  if (best_count < 3) {
    std::ostringstream msg;
    msg << "no table in view: no plane within " << o.max_table_tilt_deg << " deg of horizontal among "
        << samples.size() << " depth samples";
    result.message = msg.str();
    return result;
  }
  for (int refine = 0; refine < 2; ++refine) {
    std::vector<Vec3> inliers;
    for (const Vec3& p : samples) {
      if (std::abs(best.Height(p)) < o.plane_tolerance_m) inliers.push_back(p);
    }
    TablePlane refined;
    if (!FitPlane(inliers, &refined)) break;
    best.normal = refined.normal;
    best.offset = refined.offset;
  }

  const double t_ransac = ms_since();
  // Heights of every valid pixel; table inliers.
  int inliers = 0;
  double sq = 0.0;
  float* all_heights = result.heights.ptr<float>(0);
  const double height_at_camera = best.Height(trans);
  const double height_step = best.normal.dot(ray_step);
  for (int v = 0; v < h; ++v) {
    const double row_rate = best.normal.dot(row_start[v]);  // height change per metre of depth at u = 0
    for (int u = 0; u < w; ++u) {
      const int idx = v * w + u;
      const float d = all_depths[idx];
      if (!depth_ok(d)) continue;
      const double ht = height_at_camera + d * (row_rate + u * height_step);
      all_heights[idx] = static_cast<float>(ht);
      if (std::abs(ht) < o.plane_tolerance_m) {
        ++inliers;
        sq += ht * ht;
      }
    }
  }
  best.inlier_pixels = inliers;
  best.rms_m = inliers > 0 ? std::sqrt(sq / inliers) : 0.0;
  const double fraction = static_cast<double>(inliers) / static_cast<double>(valid_count);
  if (fraction < o.min_table_fraction || std::acos(std::min(1.0, best.normal.z())) > Radians(o.max_table_tilt_deg)) {
    std::ostringstream msg;
    msg << "no table in view: the best horizontal plane holds " << inliers << " pixels (" << fraction * 100
        << " % of the depth returns, need " << o.min_table_fraction * 100 << " %)";
    result.message = msg.str();
    return result;
  }
  result.table = best;

  // Pixels above the table, grouped into 3-D connected clusters.
  const float min_height = static_cast<float>(o.min_object_height_m);
  auto above = [&](int idx) { return all_heights[idx] > min_height; };  // false for NaN
  const double gap_per_metre = 3.0 / cam.fx;
  auto connected_3d = [&](int a, int b) {
    const double gap = o.neighbour_gap_m + gap_per_metre * all_depths[a];
    return (point_at(a) - point_at(b)).squaredNorm() < gap * gap;
  };
  auto chroma_of = [&](int idx, double* cr, double* cg) {
    const cv::Vec3b& c = frame.rgb.at<cv::Vec3b>(idx / w, idx % w);
    const double sum = static_cast<double>(c[0]) + c[1] + c[2];
    if (sum < 45.0) return false;  // too dark for a chromaticity
    *cr = c[0] / sum;
    *cg = c[1] / sum;
    return true;
  };
  auto same_colour = [&](int a, int b) {
    double ra, ga, rb, gb;
    const bool ca = chroma_of(a, &ra, &ga), cb = chroma_of(b, &rb, &gb);
    if (!ca || !cb) return ca == cb;
    return std::hypot(ra - rb, ga - gb) < o.chroma_step;
  };
  // Flood fill from `seed` over pixels that `allowed` admits (unvisited ones) and `linked` joins;
  // writes `id` into `labels`. Clusters get ids >= 0, masks ids <= kFirstMaskId, -1 is unvisited.
  cv::Mat label(h, w, CV_32SC1, cv::Scalar(-1));
  int* all_labels = label.ptr<int>(0);
  constexpr int kFirstMaskId = -2;
  auto flood = [&](cv::Mat& labels, int seed, int id, auto&& allowed, auto&& linked) {
    std::vector<int> out{seed};
    labels.at<int>(seed / w, seed % w) = id;
    for (size_t k = 0; k < out.size(); ++k) {
      const int idx = out[k], u = idx % w, v = idx / w;
      const int nbr[4][2] = {{u - 1, v}, {u + 1, v}, {u, v - 1}, {u, v + 1}};
      for (const auto& q : nbr) {
        if (q[0] < 0 || q[1] < 0 || q[0] >= w || q[1] >= h) continue;
        const int j = q[1] * w + q[0];
        if (!allowed(j)) continue;
        if (!linked(idx, j)) continue;
        labels.at<int>(q[1], q[0]) = id;
        out.push_back(j);
      }
    }
    return out;
  };
  const double t_heights = ms_since();
  std::vector<Cluster> clusters;
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      if (above(v * w + u) && label.at<int>(v, u) == -1) {
        clusters.push_back({flood(label, v * w + u, static_cast<int>(clusters.size()),
                                  [&](int j) { return all_labels[j] == -1 && above(j); }, connected_3d)});
      }
    }
  }

  const double t_clusters = ms_since();
  const int min_pixels = std::max(
      6, static_cast<int>(std::lround(o.min_region_pixels_640 * (static_cast<double>(w) * h) / (640.0 * 360.0))));
  const Vec3 e1 = (Vec3::UnitX() - best.normal * best.normal.x()).normalized();
  const Vec3 e2 = best.normal.cross(e1);
  int kept_clusters = 0;
  for (size_t ci = 0; ci < clusters.size(); ++ci) {
    const std::vector<int>& px = clusters[ci].pixels;
    const char* reason = nullptr;
    bool occluded = false;
    if (static_cast<int>(px.size()) < min_pixels) {
      reason = "too small";
    } else {
      std::vector<float> hs;
      hs.reserve(px.size());
      double min1 = 1e9, max1 = -1e9, min2 = 1e9, max2 = -1e9;
      bool border = false;
      for (int idx : px) {
        const int u = idx % w, v = idx / w;
        border = border || u == 0 || v == 0 || u == w - 1 || v == h - 1;
        hs.push_back(result.heights.at<float>(v, u));
        const Vec3 p = point_at(idx);
        min1 = std::min(min1, e1.dot(p));
        max1 = std::max(max1, e1.dot(p));
        min2 = std::min(min2, e2.dot(p));
        max2 = std::max(max2, e2.dot(p));
      }
      const double top = Percentile(hs, 0.97), bottom = Percentile(hs, 0.03);
      if (border) {
        reason = "touches the image border";
      } else if (top > o.max_object_height_m) {
        reason = "too tall for a tabletop object";
      } else if (std::max(max1 - min1, max2 - min2) > o.max_object_footprint_m) {
        reason = "too wide for a tabletop object";
      } else if (bottom > o.max_bottom_height_m) {
        // Floating unless its foot is hidden behind a nearer object (pixels just below it in the
        // image are nearer to the camera) rather than open to the table.
        int nearer = 0, open = 0;
        for (int idx : px) {
          const int u = idx % w, v = idx / w;
          if (v + 1 >= h || label.at<int>(v + 1, u) == static_cast<int>(ci)) continue;
          const float d_below = frame.depth.at<float>(v + 1, u);
          if (above(idx + w) && d_below < frame.depth.at<float>(v, u) - 0.02f) {
            ++nearer;
          } else {
            ++open;
          }
        }
        occluded = nearer > open;
        if (!occluded) reason = "does not rest on the table";
      }
    }
    if (reason) {
      if (static_cast<int>(px.size()) >= min_pixels) {
        ++result.rejected_clusters;
        Log().debug("perception: cluster {} ({} px) rejected: {}", ci, px.size(), reason);
      }
      continue;
    }
    ++kept_clusters;
    // Split the cluster by chromaticity (and 3-D continuity) into one mask per object.
    const int cluster_id = static_cast<int>(ci);
    for (int seed : px) {
      if (all_labels[seed] != cluster_id) continue;  // already in a mask
      const int mask_id = kFirstMaskId - static_cast<int>(result.candidates.size());
      std::vector<int> region = flood(
          label, seed, mask_id, [&](int j) { return all_labels[j] == cluster_id; },
          [&](int a, int b) { return connected_3d(a, b) && same_colour(a, b); });
      if (static_cast<int>(region.size()) < min_pixels) continue;
      Candidate cand;
      std::sort(region.begin(), region.end());
      int u0 = w, v0 = h, u1 = -1, v1 = -1;
      for (int idx : region) {
        u0 = std::min(u0, idx % w);
        u1 = std::max(u1, idx % w);
        v0 = std::min(v0, idx / w);
        v1 = std::max(v1, idx / w);
      }
      cand.box = cv::Rect(u0, v0, u1 - u0 + 1, v1 - v0 + 1);
      cand.pixels = std::move(region);
      cand.cluster = static_cast<int>(ci);
      cand.bottom_occluded = occluded;
      result.candidates.push_back(std::move(cand));
    }
  }
  Log().debug("perception: segmentation stages (cumulative ms): back-projection {:.1f}, RANSAC {:.1f}, heights {:.1f}, "
              "clusters {:.1f}, masks {:.1f}", t_backproject, t_ransac, t_heights, t_clusters, ms_since());
  Log().debug("perception: table normal ({:.4f}, {:.4f}, {:.4f}) offset {:.4f}, {} inliers; {} clusters, {} kept, {} candidates",
              best.normal.x(), best.normal.y(), best.normal.z(), best.offset, inliers, clusters.size(),
              kept_clusters, result.candidates.size());
  return result;
}

}  // namespace kecra::perception
