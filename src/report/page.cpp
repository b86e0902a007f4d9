#include "page.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "kecra/core/error.hpp"

namespace kecra::report {
namespace {

namespace fs = std::filesystem;

constexpr int kThumbnailWidth = 320;  // pixels: checkpoint images on the HTML page

// The page's style: readable on screen and in print, in colour and in grey.
constexpr const char* kStyle = R"css(
body { font-family: "DejaVu Sans", Helvetica, Arial, sans-serif; margin: 2em auto; max-width: 1180px; padding: 0 1em; color: #111; line-height: 1.4; }
h1 { font-size: 1.6em; margin-bottom: 0.2em; } h2 { border-bottom: 1px solid #999; padding-bottom: 0.15em; margin-top: 1.8em; }
table { border-collapse: collapse; margin: 0.6em 0 1em; font-size: 0.9em; }
th, td { border: 1px solid #999; padding: 0.25em 0.5em; vertical-align: top; text-align: left; }
th { background: #eee; } td.num { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
.warnings { border: 2px solid #a60; background: #fff6e0; padding: 0.4em 1em; margin: 1em 0; }
figure { margin: 1em 0; } figure img.plot { max-width: 100%; height: auto; border: 1px solid #ccc; }
figcaption { font-size: 0.9em; color: #333; }
details.trial { border: 1px solid #bbb; margin: 0.6em 0; padding: 0.3em 0.8em; }
details.trial > summary { cursor: pointer; font-weight: bold; }
pre { background: #f4f4f4; padding: 0.5em; overflow-x: auto; white-space: pre-wrap; font-size: 0.85em; }
.images { display: flex; flex-wrap: wrap; gap: 0.6em; } .images figure { margin: 0; }
video { max-width: 100%; border: 1px solid #ccc; }
@media print { details.trial { break-inside: avoid; } video { display: none; } }
)css";

class HtmlWriter final : public PageWriter {
 public:
  PlotFormat plot_format() const override { return PlotFormat::kSvg; }

  void Heading(int level, const std::string& text, const std::string& anchor) override {
    const std::string tag = "h" + std::to_string(std::clamp(level, 1, 4));
    body_ << "<" << tag << (anchor.empty() ? "" : " id=\"" + HtmlEscaped(anchor) + "\"") << ">" << HtmlEscaped(text) << "</" << tag << ">\n";
  }
  void Paragraph(const std::string& text) override { body_ << "<p>" << HtmlEscaped(text) << "</p>\n"; }
  void Warnings(const std::vector<std::string>& warnings) override {
    if (warnings.empty()) return;
    body_ << "<div class=\"warnings\" id=\"warnings\"><p><strong>What this page could not show</strong></p><ul>\n";
    for (const std::string& w : warnings) body_ << "<li>" << HtmlEscaped(w) << "</li>\n";
    body_ << "</ul></div>\n";
  }
  void Table(const TableData& table) override {
    body_ << "<table" << (table.id.empty() ? "" : " id=\"" + HtmlEscaped(table.id) + "\"") << "><thead><tr>";
    for (const std::string& h : table.headers) body_ << "<th>" << HtmlEscaped(h) << "</th>";
    body_ << "</tr></thead><tbody>\n";
    for (const auto& row : table.rows) {
      body_ << "<tr>";
      for (std::size_t c = 0; c < row.size(); ++c) {
        const bool numeric = c < table.numeric.size() && table.numeric[c];
        body_ << (numeric ? "<td class=\"num\">" : "<td>") << HtmlEscaped(row[c]) << "</td>";
      }
      body_ << "</tr>\n";
    }
    body_ << "</tbody></table>\n";
  }
  void Plot(const PlotSpec& plot, const std::string& picture) override {
    body_ << "<figure class=\"plot\" id=\"plot-" << HtmlEscaped(plot.id) << "\"><img class=\"plot\" alt=\"" << HtmlEscaped(plot.title)
          << "\" width=\"" << plot.width << "\" height=\"" << plot.height << "\" src=\"data:image/svg+xml;base64," << Base64(picture)
          << "\"><figcaption>" << HtmlEscaped(plot.title) << "</figcaption></figure>\n";
  }
  bool Image(const std::string& caption, const fs::path& png) override {
    const cv::Mat image = cv::imread(png.string(), cv::IMREAD_COLOR);
    if (image.empty()) return false;
    cv::Mat small = image;
    if (image.cols > kThumbnailWidth) {
      cv::resize(image, small, cv::Size(kThumbnailWidth, image.rows * kThumbnailWidth / image.cols), 0, 0, cv::INTER_AREA);
    }
    std::vector<unsigned char> jpeg;
    if (!cv::imencode(".jpg", small, jpeg, {cv::IMWRITE_JPEG_QUALITY, 85})) return false;
    if (!in_images_) body_ << "<div class=\"images\">\n";
    in_images_ = true;
    body_ << "<figure><img class=\"checkpoint\" alt=\"" << HtmlEscaped(caption) << "\" width=\"" << small.cols << "\" height=\"" << small.rows
          << "\" src=\"data:image/jpeg;base64," << Base64(std::string(jpeg.begin(), jpeg.end())) << "\"><figcaption>"
          << HtmlEscaped(caption) << "</figcaption></figure>\n";
    return true;
  }
  void Video(const std::string& caption, const std::string& relative) override {
    CloseImages();
    body_ << "<figure><video controls muted preload=\"metadata\" width=\"320\" height=\"240\" src=\"" << HtmlEscaped(relative)
          << "\"></video><figcaption>" << HtmlEscaped(caption) << " (<a href=\"" << HtmlEscaped(relative) << "\">file</a>)</figcaption></figure>\n";
  }
  void Preformatted(const std::string& text) override {
    CloseImages();
    body_ << "<pre>" << HtmlEscaped(text) << "</pre>\n";
  }
  void BeginTrial(const std::string& summary, const std::string& anchor, bool open) override {
    body_ << "<details class=\"trial\" id=\"" << HtmlEscaped(anchor) << "\"" << (open ? " open" : "") << "><summary>" << HtmlEscaped(summary)
          << "</summary>\n";
  }
  void EndTrial() override {
    CloseImages();
    body_ << "</details>\n";
  }
  std::string Fragment() override {
    CloseImages();
    return body_.str();
  }
  std::string Page(const std::string& title, const std::string& fragments) const override {
    return "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">"
           "<title>" + HtmlEscaped(title) + "</title><style>" + kStyle + "</style></head><body>\n" + fragments + "</body></html>\n";
  }

 private:
  void CloseImages() {
    if (in_images_) body_ << "</div>\n";
    in_images_ = false;
  }
  std::ostringstream body_;
  bool in_images_ = false;
};

// `text` as one Markdown table cell (pipes escaped, line breaks as spaces).
std::string MarkdownCell(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '|') out += "\\|";
    else if (c == '\n' || c == '\r') out += ' ';
    else out += c;
  }
  return out;
}

class MarkdownWriter final : public PageWriter {
 public:
  MarkdownWriter(fs::path media_dir, std::string media_link) : media_dir_(std::move(media_dir)), media_link_(std::move(media_link)) {}
  PlotFormat plot_format() const override { return PlotFormat::kPng; }

  void Heading(int level, const std::string& text, const std::string& anchor) override {
    if (!anchor.empty()) out_ << "<a id=\"" << HtmlEscaped(anchor) << "\"></a>\n\n";
    out_ << std::string(static_cast<std::size_t>(std::clamp(level, 1, 4)), '#') << " " << text << "\n\n";
  }
  void Paragraph(const std::string& text) override { out_ << text << "\n\n"; }
  void Warnings(const std::vector<std::string>& warnings) override {
    if (warnings.empty()) return;
    out_ << "> **What this page could not show**\n>\n";
    for (const std::string& w : warnings) out_ << "> - " << w << "\n";
    out_ << "\n";
  }
  void Table(const TableData& table) override {
    out_ << "|";
    for (const std::string& h : table.headers) out_ << " " << MarkdownCell(h) << " |";
    out_ << "\n|";
    for (std::size_t c = 0; c < table.headers.size(); ++c) out_ << (c < table.numeric.size() && table.numeric[c] ? " ---: |" : " --- |");
    out_ << "\n";
    for (const auto& row : table.rows) {
      out_ << "|";
      for (const std::string& cell : row) out_ << " " << MarkdownCell(cell) << " |";
      out_ << "\n";
    }
    out_ << "\n";
  }
  void Plot(const PlotSpec& plot, const std::string& picture) override {
    const std::string name = "plot_" + plot.id + ".png";
    Write(name, picture);
    out_ << "![" << plot.title << "](" << media_link_ << "/" << name << ")\n\n*" << plot.title << "*\n\n";
  }
  bool Image(const std::string& caption, const fs::path& png) override {
    std::ifstream in(png, std::ios::binary);
    if (!in) return false;
    std::ostringstream bytes;
    bytes << in.rdbuf();
    const std::string name = "image_" + std::to_string(++images_) + ".png";
    Write(name, bytes.str());
    out_ << "![" << caption << "](" << media_link_ << "/" << name << ") ";
    return true;
  }
  void Video(const std::string& caption, const std::string& relative) override {
    out_ << "\n\n[Video: " << caption << "](" << relative << ")\n\n";
  }
  void Preformatted(const std::string& text) override { out_ << "\n\n```text\n" << text << (text.empty() || text.back() != '\n' ? "\n" : "") << "```\n\n"; }
  void BeginTrial(const std::string& summary, const std::string& anchor, bool) override { Heading(4, summary, anchor); }
  void EndTrial() override { out_ << "\n\n---\n\n"; }
  std::string Fragment() override { return out_.str(); }
  std::string Page(const std::string&, const std::string& fragments) const override { return fragments; }

 private:
  void Write(const std::string& name, const std::string& bytes) {
    fs::create_directories(media_dir_);
    std::ofstream file(media_dir_ / name, std::ios::binary);
    if (!file || !(file << bytes) || !file.flush()) throw Error("cannot write " + (media_dir_ / name).string());
  }
  fs::path media_dir_;
  std::string media_link_;
  std::ostringstream out_;
  int images_ = 0;
};

}  // namespace

std::string HtmlEscaped(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string Base64(const std::string& bytes) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = static_cast<unsigned char>(bytes[i]) << 16 | static_cast<unsigned char>(bytes[i + 1]) << 8 |
                       static_cast<unsigned char>(bytes[i + 2]);
    out += kAlphabet[v >> 18 & 63], out += kAlphabet[v >> 12 & 63], out += kAlphabet[v >> 6 & 63], out += kAlphabet[v & 63];
  }
  if (i + 1 == bytes.size()) {
    const unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    out += kAlphabet[v >> 18 & 63], out += kAlphabet[v >> 12 & 63], out += "==";
  } else if (i + 2 == bytes.size()) {
    const unsigned v = static_cast<unsigned char>(bytes[i]) << 16 | static_cast<unsigned char>(bytes[i + 1]) << 8;
    out += kAlphabet[v >> 18 & 63], out += kAlphabet[v >> 12 & 63], out += kAlphabet[v >> 6 & 63], out += '=';
  }
  return out;
}

std::unique_ptr<PageWriter> MakeHtmlWriter() { return std::make_unique<HtmlWriter>(); }
std::unique_ptr<PageWriter> MakeMarkdownWriter(fs::path media_dir, std::string media_link) {
  return std::make_unique<MarkdownWriter>(std::move(media_dir), std::move(media_link));
}

}  // namespace kecra::report
