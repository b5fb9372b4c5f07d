#pragma once
#include <filesystem>
#include <string>
#include <string_view>

namespace gw {
// Lower-case hex SHA-256 (FIPS 180-4) of a byte string / of a file's contents.
std::string sha256_hex(std::string_view data);
std::string sha256_file(const std::filesystem::path& path);
}  // namespace gw
