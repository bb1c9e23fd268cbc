#include "page.hpp"

#include <fmt/core.h>

#include <fstream>

#include "dsc/error.hpp"

namespace dsc::report {

namespace {

constexpr std::string_view kStyle = R"(
body { font-family: sans-serif; font-size: 14px; margin: 1.5em auto; max-width: 1200px;
       color: #222; padding: 0 1em; }
h1 { font-size: 1.6em; } h2 { font-size: 1.25em; border-bottom: 1px solid #ccc;
     margin-top: 2em; }
table { border-collapse: collapse; margin: 0.8em 0; font-size: 12px; }
th, td { border: 1px solid #ddd; padding: 3px 7px; text-align: right; }
th { background: #f3f3f3; } td:first-child, th:first-child { text-align: left; }
.paper { color: #777; background: #fafafa; }
.win { font-weight: bold; color: #1a7f37; }
figure { margin: 0.6em 0; } figure.test svg { max-width: 100%; height: auto; }
.grid { display: flex; flex-wrap: wrap; gap: 10px; }
.card { border: 1px solid #e3e3e3; padding: 6px; margin: 0; break-inside: avoid; }
.thumbs img { width: 64px; height: 64px; image-rendering: pixelated; border: 1px solid #ccc;
              margin: 1px; }
.legend span { margin-right: 1em; white-space: nowrap; }
.legend i { display: inline-block; width: 10px; height: 10px; margin-right: 4px; }
.findings { background: #f6f8fa; padding: 0.6em; border-left: 3px solid #1f77b4; }
nav { margin: 0.5em 0 1em; } pre { background: #f6f8fa; padding: 0.6em; overflow-x: auto; }
@media print { nav { display: none; } .card, figure, table { break-inside: avoid; } }
)";

}  // namespace

std::string page(std::string_view title, std::string_view body) {
  return fmt::format(
      "<!DOCTYPE html>\n<html lang=en>\n<head>\n<meta charset=\"utf-8\">\n"
      "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
      "<title>{}</title>\n<style>{}</style>\n</head>\n<body>\n{}</body>\n</html>\n",
      html_escape(title), kStyle, body);
}

void write_page(const std::filesystem::path& file, const std::string& html) {
  std::ofstream out(file, std::ios::binary);
  out << html;
  out.close();
  if (!out) throw DataError(Location{file.string()}, "cannot write");
}

}  // namespace dsc::report
