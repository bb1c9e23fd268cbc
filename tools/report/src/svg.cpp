#include "dsc/report/svg.hpp"

#include <fmt/core.h>

#include <cmath>

namespace dsc::report {

std::string xml_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string num(double v) {
  if (!std::isfinite(v)) return "0";
  std::string s = fmt::format("{:.2f}", v);
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

Svg::Svg(double width, double height) : width_(width), height_(height) {}

void Svg::open() {
  if (!pending_title_.empty()) body_ += "<g><title>" + pending_title_ + "</title>";
}

void Svg::close() {
  if (!pending_title_.empty()) {
    body_ += "</g>";
    pending_title_.clear();
  }
  body_ += '\n';
}

Svg& Svg::title(std::string_view tooltip) {
  pending_title_ = xml_escape(tooltip);
  return *this;
}

Svg& Svg::rect(double x, double y, double w, double h, std::string_view style) {
  open();
  body_ += fmt::format(R"(<rect x="{}" y="{}" width="{}" height="{}" {}/>)", num(x), num(y),
                       num(std::max(0.0, w)), num(std::max(0.0, h)), style);
  close();
  return *this;
}

Svg& Svg::line(double x1, double y1, double x2, double y2, std::string_view style) {
  open();
  body_ += fmt::format(R"(<line x1="{}" y1="{}" x2="{}" y2="{}" {}/>)", num(x1), num(y1), num(x2),
                       num(y2), style);
  close();
  return *this;
}

Svg& Svg::circle(double cx, double cy, double r, std::string_view style) {
  open();
  body_ += fmt::format(R"(<circle cx="{}" cy="{}" r="{}" {}/>)", num(cx), num(cy), num(r), style);
  close();
  return *this;
}

Svg& Svg::polyline(std::string_view points, std::string_view style) {
  open();
  body_ += fmt::format(R"(<polyline points="{}" fill="none" {}/>)", points, style);
  close();
  return *this;
}

Svg& Svg::text(double x, double y, std::string_view text, std::string_view style,
               std::string_view anchor) {
  open();
  body_ += fmt::format(R"(<text x="{}" y="{}" text-anchor="{}" {}>{}</text>)", num(x), num(y),
                       anchor, style, xml_escape(text));
  close();
  return *this;
}

Svg& Svg::raw(std::string_view svg) {
  body_ += svg;
  body_ += '\n';
  return *this;
}

std::string Svg::str() const {
  return fmt::format(
      R"(<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 {} {}" width="{}" height="{}" font-family="sans-serif" font-size="11">)"
      "\n{}</svg>",
      num(width_), num(height_), num(width_), num(height_), body_);
}

}  // namespace dsc::report
