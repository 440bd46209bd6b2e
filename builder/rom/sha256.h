#pragma once
// SHA-256 (FIPS 180-4) of files, for the provenance of a ROM: small, no extra dependency.
#include <string>

namespace isoquad::rom {

// Returns the lowercase hex SHA-256 of `data`.
std::string sha256Hex(const std::string& data);
// Returns the lowercase hex SHA-256 of the file at `path`; throws std::runtime_error if unreadable.
std::string sha256File(const std::string& path);

}  // namespace isoquad::rom
