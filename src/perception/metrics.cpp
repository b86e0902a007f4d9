#include "kecra/perception/metrics.hpp"

#include <algorithm>
#include <cstdio>

#include "kecra/perception/lexicon.hpp"

namespace kecra::perception {

PerceptionMetrics EvaluatePerception(const sim::SceneState& state, const PerceptionResult& result,
                                     const cv::Mat& labels, double match_radius_m) {
  PerceptionMetrics metrics;
  const sim::SceneModel& scene = state.model();
  int measured = 0;
  for (const std::string& query : result.queries) {
    ObjectMetrics om;
    om.query = query;
    if (auto index = scene.FindObject(query)) {
      om.truth_object = *index;
      const bool on_table = state.ObjectPose(*index).position.z() > scene.table_top_z();
      const bool visible = labels.empty() || cv::countNonZero(labels == *index) > 0;
      om.truth_present = on_table && visible;
    }
    const auto found = std::find_if(result.objects.begin(), result.objects.end(),
                                    [&](const PerceivedObject& o) { return o.name == query; });
    om.detected = found != result.objects.end();
    if (om.detected && om.truth_object >= 0 && om.truth_present) {
      om.position_error_m = (found->centre - state.ObjectPose(om.truth_object).position).norm();
      om.size_error_m = (found->size - TrueObjectSize(state, om.truth_object)).cwiseAbs().maxCoeff();
      om.correct = om.position_error_m <= match_radius_m;
    }
    if (om.correct) {
      ++metrics.true_positives;
      metrics.mean_position_error_m += om.position_error_m;
      metrics.mean_size_error_m += om.size_error_m;
      metrics.max_position_error_m = std::max(metrics.max_position_error_m, om.position_error_m);
      metrics.max_size_error_m = std::max(metrics.max_size_error_m, om.size_error_m);
      ++measured;
    } else {
      if (om.detected) ++metrics.false_positives;
      if (om.truth_present) ++metrics.false_negatives;
    }
    metrics.objects.push_back(om);
  }
  if (measured > 0) {
    metrics.mean_position_error_m /= measured;
    metrics.mean_size_error_m /= measured;
  }
  const int detections = metrics.true_positives + metrics.false_positives;
  const int wanted = metrics.true_positives + metrics.false_negatives;
  metrics.precision = detections > 0 ? static_cast<double>(metrics.true_positives) / detections : 1.0;
  metrics.recall = wanted > 0 ? static_cast<double>(metrics.true_positives) / wanted : 1.0;
  return metrics;
}

std::string FormatMetrics(const PerceptionMetrics& m) {
  char buf[256];
  std::snprintf(buf, sizeof(buf),
                "Metrics: precision %.3f, recall %.3f (TP %d, FP %d, FN %d); position error mean %.4f m, max "
                "%.4f m; size error mean %.4f m, max %.4f m\n",
                m.precision, m.recall, m.true_positives, m.false_positives, m.false_negatives,
                m.mean_position_error_m, m.max_position_error_m, m.mean_size_error_m, m.max_size_error_m);
  std::string text = buf;
  for (const ObjectMetrics& o : m.objects) {
    const char* outcome = o.correct ? "correct" : o.detected ? (o.truth_present ? "wrong place" : "false detection")
                                                             : (o.truth_present ? "missed" : "absent, not reported");
    if (o.detected && o.truth_present) {
      std::snprintf(buf, sizeof(buf), "  %s: %s, position error %.4f m, size error %.4f m\n", o.query.c_str(),
                    outcome, o.position_error_m, o.size_error_m);
    } else {
      std::snprintf(buf, sizeof(buf), "  %s: %s\n", o.query.c_str(), outcome);
    }
    text += buf;
  }
  return text;
}

}  // namespace kecra::perception
