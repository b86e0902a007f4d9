// libFuzzer target: the pose-list parser (a model's Generate Poses answer, a pose file) over any
// bytes. It must return poses or worded issues, never crash, and never accept more than the limit.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "kecra/vocab/pose.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const kecra::vocab::PoseListParse parse = kecra::vocab::ParsePoseList(text);
  for (const kecra::vocab::PoseIssue& issue : parse.issues) (void)issue.Text();
  if (parse.ok() && parse.poses.size() > kecra::vocab::kMaxPosesPerList) __builtin_trap();
  if (parse.ok()) (void)kecra::vocab::FormatPoseList(parse.poses);
  return 0;
}
