// A small SVG writer: shapes and text appended to a string, coordinates in
// user units (pixels at 100 %), y downwards. Text is XML-escaped.
#pragma once

#include <string>
#include <string_view>

namespace dsc::report {

// Escapes &, <, >, " and ' for XML text and attribute values.
[[nodiscard]] std::string xml_escape(std::string_view text);

class Svg {
 public:
  Svg(double width, double height);

  // Each call appends one element; `style` is extra attributes, e.g.
  // R"(fill="#36c" opacity="0.5")".
  Svg& rect(double x, double y, double w, double h, std::string_view style);
  Svg& line(double x1, double y1, double x2, double y2, std::string_view style);
  Svg& circle(double cx, double cy, double r, std::string_view style);
  // Points as "x1,y1 x2,y2 ..."; see polyline_points().
  Svg& polyline(std::string_view points, std::string_view style);
  // anchor: start | middle | end.
  Svg& text(double x, double y, std::string_view text, std::string_view style = "",
            std::string_view anchor = "start");
  // A tooltip for the element appended next (wraps it in <g><title>).
  Svg& title(std::string_view tooltip);
  // Raw SVG (already escaped).
  Svg& raw(std::string_view svg);

  [[nodiscard]] double width() const noexcept { return width_; }
  [[nodiscard]] double height() const noexcept { return height_; }
  // The document: <svg ...>…</svg> with a viewBox, for inlining in HTML.
  [[nodiscard]] std::string str() const;

 private:
  void open();
  void close();
  double width_, height_;
  std::string body_;
  std::string pending_title_;
};

// Numbers as SVG wants them: up to 2 decimals, no trailing zeros.
[[nodiscard]] std::string num(double v);

}  // namespace dsc::report
