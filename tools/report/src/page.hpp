// The HTML page frame shared by report.html and compare.html: one inline
// style sheet, no script, nothing from the network. Internal to the report
// library.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "dsc/report/svg.hpp"

namespace dsc::report {

inline std::string html_escape(std::string_view s) { return xml_escape(s); }

// <!DOCTYPE html> … with the style sheet, the title and the body.
[[nodiscard]] std::string page(std::string_view title, std::string_view body);

// Writes a page (throws DataError naming the file if it cannot).
void write_page(const std::filesystem::path& file, const std::string& html);

}  // namespace dsc::report
