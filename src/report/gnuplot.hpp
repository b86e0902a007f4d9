// Plots drawn by gnuplot (Debian's gnuplot-nox): a plot is a script body and its data files,
// written to a private temporary folder and run by the gnuplot program with a time limit; the
// picture comes back as SVG text or PNG bytes. Private to the report component.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace kecra::report {

// One data file of a plot: the script reads it by `name` (a plain file name, no folder).
struct PlotData {
  std::string name;
  std::string text;
};

// One plot: gnuplot commands after the terminal and output are set (axes, styles, `plot ...`).
struct PlotSpec {
  std::string id;        // a short file-name-safe name, e.g. "success"
  std::string title;     // for people (the page's caption and the image's alt text)
  std::string body;      // the script, reading PlotData files by name
  std::vector<PlotData> data;
  int width = 760;       // pixels
  int height = 420;
};

enum class PlotFormat { kSvg, kPng };

// Runs gnuplot. Construct once per report.
class Gnuplot {
 public:
  // `program`: a name on PATH or a path; `timeout_s`: the limit for one plot, wall seconds.
  Gnuplot(std::string program, double timeout_s);
  ~Gnuplot();
  Gnuplot(const Gnuplot&) = delete;
  Gnuplot& operator=(const Gnuplot&) = delete;

  // Empty when gnuplot runs here; otherwise why not (e.g. "gnuplot was not found on PATH; install gnuplot-nox").
  const std::string& unavailable() const { return unavailable_; }
  // The plot's picture (SVG text or PNG bytes). Throws kecra::Error with gnuplot's own message
  // (its stderr, cut) for a script it refuses, or when it runs past the time limit.
  std::string Draw(const PlotSpec& plot, PlotFormat format);

 private:
  // Runs gnuplot on `script` in the temporary folder; returns its exit status, stderr in `err`.
  int RunScript(const std::filesystem::path& script, std::string& err);

  std::string program_;
  double timeout_s_;
  std::filesystem::path dir_;  // the private temporary folder (removed with this object)
  std::string unavailable_;
};

// `text` quoted for a gnuplot string in double quotes (backslashes, quotes and newlines escaped).
std::string GnuplotQuoted(const std::string& text);

}  // namespace kecra::report
