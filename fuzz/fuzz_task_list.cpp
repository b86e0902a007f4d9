// libFuzzer target: the sub-task answer parser (a model's Plan Tasks answer) over any bytes. It
// must return tasks or errors, never crash, and never accept more than the limit.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "kecra/vocab/task.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const kecra::vocab::TaskListParse parse = kecra::vocab::ParseTaskList(text);
  if (parse.ok() && parse.tasks.size() > kecra::vocab::kMaxSubTasks) __builtin_trap();
  if (parse.ok()) (void)kecra::vocab::DescribeTaskList(parse.tasks);
  return 0;
}
