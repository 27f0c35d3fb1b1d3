#pragma once
/// @file
/// Base64 (RFC 4648, standard alphabet) as VTK's XML formats and glTF data URIs use it.

#include <cstdint>
#include <string>
#include <vector>

namespace msk {

/// Decodes `n` characters (whitespace skipped, '=' padding allowed at the end of a group);
/// returns false on a character outside the alphabet or a truncated group.
bool DecodeBase64(const char* text, std::size_t n, std::vector<std::uint8_t>& out);
std::string EncodeBase64(const std::uint8_t* data, std::size_t n);

}  // namespace msk
