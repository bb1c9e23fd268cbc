// The bodies shared by the fuzz targets of one reader with two input kinds
// (CARMEN plain / gzip; map_server with a PGM / a PNG image).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "dsc/carmen.hpp"
#include "dsc/error.hpp"
#include "dsc/map_io.hpp"
#include "fuzz_support.hpp"

namespace dsc::fuzz {

// The input is a CARMEN log (plain text or gzip bytes, as the file holds
// them) written to scratch/`file_name`; an odd input size reads it with
// odometry poses, an even one with laser poses. All scans are read.
inline void fuzz_carmen(const std::uint8_t* data, std::size_t size, const std::string& file_name) {
  try {
    CarmenOptions options;
    if (size % 2 == 1) options.pose = CarmenOptions::PoseSource::kOdometry;
    CarmenReader reader(scratch().write(file_name, as_text(data, size)), options);
    Scan scan;
    while (reader.next(scan)) {
    }
  } catch (const Error&) {
    // The documented answer to bad input.
  }
}

// Separates the map_server YAML from the image in a map input.
inline constexpr std::string_view kMapImageSeparator = "\n%%IMAGE%%\n";

// The input is `YAML + kMapImageSeparator + image bytes`, or image bytes only
// (then the YAML is a fixed one naming the image, mode and negate chosen by
// the input size: trinary/scale/raw × 0/1). Both are written to the scratch
// folder as map.yaml and `image_name`, and read with read_map_server.
inline void fuzz_map(const std::uint8_t* data, std::size_t size, const std::string& image_name) {
  try {
    const std::string input = as_text(data, size);
    const std::size_t sep = input.find(kMapImageSeparator);
    std::string yaml;
    std::string_view image = input;
    if (sep != std::string::npos) {
      yaml = input.substr(0, sep);
      image = std::string_view(input).substr(sep + kMapImageSeparator.size());
    } else {
      static const char* const modes[] = {"trinary", "scale", "raw"};
      yaml = "image: " + image_name + "\nresolution: 0.1\norigin: [-1.0, -2.0, 0.0]\n";
      yaml += "occupied_thresh: 0.65\nfree_thresh: 0.196\nnegate: ";
      yaml += (size / 3) % 2 == 0 ? "0" : "1";
      yaml += "\nmode: ";
      yaml += modes[size % 3];
      yaml += "\n";
    }
    (void)scratch().write(image_name, image);
    const MapServerMap m = read_map_server(scratch().write("map.yaml", yaml));
    (void)m;
  } catch (const Error&) {
    // The documented answer to bad input.
  }
}

}  // namespace dsc::fuzz
