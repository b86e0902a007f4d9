// Runs the kecra binary in a shell and captures its exit status and output (test helper).
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace kecra::testing {

struct CommandResult {
  int status = -1;     // exit status, or -1 if the process did not exit normally
  std::string output;  // stdout and stderr together
};

// Runs `kecra <arguments>` (arguments are passed to the shell as written); `input_file` is its
// standard input (default: nothing); `directory` its working directory (default: this one's).
inline CommandResult RunKecra(const std::string& arguments, const std::string& input_file = "/dev/null",
                              const std::string& directory = "") {
  const std::string command = (directory.empty() ? "" : "cd '" + directory + "' && ") + std::string(KECRA_BINARY) + " " + arguments +
                              " 2>&1 <" + input_file;
  CommandResult result;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return result;
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) result.output.append(buffer.data(), n);
  const int raw = pclose(pipe);
  result.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return result;
}

}  // namespace kecra::testing
