// The report's page writers: one content model (headings, paragraphs, tables, plots, images,
// videos, trial sections) written as self-contained HTML or as Markdown with files in the media
// folder. Private to the report component.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "gnuplot.hpp"
#include "kecra/report/report.hpp"

namespace kecra::report {

// A table: headers, rows of cells (plain text), which columns are numbers (right-aligned).
struct TableData {
  std::vector<std::string> headers;
  std::vector<std::vector<std::string>> rows;
  std::vector<bool> numeric;  // per column (missing: text)
  std::string id;             // an anchor for the page ("" none)
};

class PageWriter {
 public:
  virtual ~PageWriter() = default;
  // The format plots are drawn in for this page.
  virtual PlotFormat plot_format() const = 0;
  // A heading of `level` 1..4, with an anchor ("" none).
  virtual void Heading(int level, const std::string& text, const std::string& anchor = "") = 0;
  virtual void Paragraph(const std::string& text) = 0;
  // A list of problems, shown apart.
  virtual void Warnings(const std::vector<std::string>& warnings) = 0;
  virtual void Table(const TableData& table) = 0;
  // A plot's picture (SVG text or PNG bytes, per plot_format()).
  virtual void Plot(const PlotSpec& plot, const std::string& picture) = 0;
  // A checkpoint image (a PNG file); false (nothing written) when it cannot be read.
  virtual bool Image(const std::string& caption, const std::filesystem::path& png) = 0;
  // A video in the media folder, by its path relative to the page.
  virtual void Video(const std::string& caption, const std::string& relative) = 0;
  virtual void Preformatted(const std::string& text) = 0;
  // A trial's section (collapsible in HTML; `open` shows it unfolded).
  virtual void BeginTrial(const std::string& summary, const std::string& anchor, bool open) = 0;
  virtual void EndTrial() = 0;
  // What was written so far (an HTML body fragment, or Markdown).
  virtual std::string Fragment() = 0;
  // The whole page around `fragments` (Fragment()s of writers of this format, in order).
  virtual std::string Page(const std::string& title, const std::string& fragments) const = 0;
};

// `media_dir`: where files of the page go (Markdown's plots and images); `media_link`: its path
// relative to the page, for links.
std::unique_ptr<PageWriter> MakeHtmlWriter();
std::unique_ptr<PageWriter> MakeMarkdownWriter(std::filesystem::path media_dir, std::string media_link);

// `text` with &, <, >, " and ' escaped for HTML.
std::string HtmlEscaped(const std::string& text);
// RFC 4648 base64 of `bytes`.
std::string Base64(const std::string& bytes);

}  // namespace kecra::report
