// Content hashes of files (OpenSSL's SHA-256).
#pragma once

#include <filesystem>
#include <string>

namespace dsc {

// The SHA-256 of the file's bytes as 64 lowercase hex digits, the same text
// `sha256sum FILE` prints. Throws DataError naming the file if it cannot be
// read.
[[nodiscard]] std::string sha256_file(const std::filesystem::path& file);

}  // namespace dsc
