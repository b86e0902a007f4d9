#include "gnuplot.hpp"

#include <fcntl.h>
#include <signal.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

#include "kecra/core/error.hpp"
#include "kecra/core/paths.hpp"
#include "kecra/core/text.hpp"

namespace kecra::report {
namespace {

namespace fs = std::filesystem;

// What gnuplot wrote (a picture, its messages); a plot of several MB is already absurd.
constexpr std::uintmax_t kMaxPlotBytes = 64u << 20;

void WriteWhole(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  if (!out || !(out << text) || !out.flush()) throw Error("cannot write the plot file " + path.string());
}

constexpr int kExecFailed = 127;

}  // namespace

std::string GnuplotQuoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '\\' || c == '"') out += '\\', out += c;
    else if (c == '\n') out += "\\n";
    else if (static_cast<unsigned char>(c) >= 0x20) out += c;
  }
  return out + "\"";
}

Gnuplot::Gnuplot(std::string program, double timeout_s) : program_(std::move(program)), timeout_s_(timeout_s) {
  std::string pattern = (fs::temp_directory_path() / "kecra-plots-XXXXXX").string();
  if (!mkdtemp(pattern.data())) {
    unavailable_ = "cannot make a temporary folder for plots in " + fs::temp_directory_path().string();
    return;
  }
  dir_ = pattern;
  WriteWhole(dir_ / "probe.gp", "set terminal svg\nexit\n");
  std::string err;
  int status = 0;
  try {
    status = RunScript(dir_ / "probe.gp", err);
  } catch (const Error& e) {
    unavailable_ = "gnuplot ('" + program_ + "') did not answer: " + e.what();
    return;
  }
  if (status == kExecFailed) {
    unavailable_ = "gnuplot ('" + program_ + "') could not be run; install gnuplot-nox (Debian) to get the plots";
  } else if (status != 0) {
    unavailable_ = "gnuplot ('" + program_ + "') has no SVG terminal (exit status " + std::to_string(status) + ": " +
                   Abbreviated(Trim(err)) + ")";
  }
}

Gnuplot::~Gnuplot() {
  std::error_code ignored;
  if (!dir_.empty()) fs::remove_all(dir_, ignored);
}

int Gnuplot::RunScript(const fs::path& script, std::string& err) {
  const fs::path err_path = dir_ / "stderr.txt";
  const pid_t pid = fork();
  if (pid < 0) throw Error("cannot start gnuplot: fork failed");
  if (pid == 0) {
    if (chdir(dir_.c_str()) != 0) _exit(kExecFailed);
    const int null_fd = open("/dev/null", O_RDWR);
    const int err_fd = open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    if (null_fd < 0 || err_fd < 0) _exit(kExecFailed);
    dup2(null_fd, STDIN_FILENO);
    dup2(null_fd, STDOUT_FILENO);
    dup2(err_fd, STDERR_FILENO);
    const std::string script_name = script.filename().string();
    execlp(program_.c_str(), program_.c_str(), script_name.c_str(), static_cast<char*>(nullptr));
    _exit(kExecFailed);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s_);
  int status = 0;
  while (true) {
    const pid_t done = waitpid(pid, &status, WNOHANG);
    if (done == pid) break;
    if (done < 0) throw Error("lost the gnuplot process");
    if (std::chrono::steady_clock::now() > deadline) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      std::ostringstream limit;
      limit << timeout_s_;
      throw Error("gnuplot ran past the " + limit.str() + " s limit for one plot and was stopped");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  err = fs::exists(err_path) ? ReadInputFile(err_path, "gnuplot's messages", kMaxPlotBytes) : "";
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

std::string Gnuplot::Draw(const PlotSpec& plot, PlotFormat format) {
  if (!unavailable_.empty()) throw Error(unavailable_);
  for (const PlotData& data : plot.data) WriteWhole(dir_ / data.name, data.text);
  const std::string output = plot.id + (format == PlotFormat::kSvg ? ".svg" : ".png");
  std::ostringstream script;
  script << (format == PlotFormat::kSvg
                 ? "set terminal svg size " + std::to_string(plot.width) + "," + std::to_string(plot.height) +
                       " noenhanced font 'DejaVu Sans,12' background rgb 'white'\n"
                 : "set terminal pngcairo size " + std::to_string(plot.width) + "," + std::to_string(plot.height) +
                       " noenhanced font 'DejaVu Sans,10' background rgb 'white'\n")
         << "set output " << GnuplotQuoted(output) << "\n"
         << "set encoding utf8\n"
         << plot.body << "\nset output\n";
  const fs::path script_path = dir_ / (plot.id + ".gp");
  WriteWhole(script_path, script.str());
  std::error_code ignored;
  fs::remove(dir_ / output, ignored);
  std::string err;
  const int status = RunScript(script_path, err);
  if (status != 0 || !fs::exists(dir_ / output)) {
    throw Error("gnuplot could not draw the plot '" + plot.title + "' (exit status " + std::to_string(status) + "): " +
                Abbreviated(Trim(err), 400));
  }
  std::string picture = ReadInputFile(dir_ / output, "plot", kMaxPlotBytes);
  for (const PlotData& data : plot.data) fs::remove(dir_ / data.name, ignored);
  fs::remove(dir_ / output, ignored);
  fs::remove(script_path, ignored);
  if (picture.empty()) throw Error("gnuplot wrote an empty picture for the plot '" + plot.title + "'");
  return picture;
}

}  // namespace kecra::report
