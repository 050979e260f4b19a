#pragma once
/// @file The .mls map file: versioned, checksummed, written atomically, strict on load.
///
/// Layout (little-endian): a 64-byte header (magic "STRATMLS", u32 version, u32 header size,
/// f64 resolution, gap, vertical_threshold, max_neighbour_dz, u32 tile size, u32 tile count,
/// u64 patch count); per tile: i32 x, i32 y, u32 patches, one u8 patch count per cell (row-major),
/// then its patches (f32 mean, f32 variance, f32 depth, i16 entropy, u8 count, u8 state); last,
/// the CRC32 of everything before it.

#include <cstdint>
#include <strata/mapping/mls_map.hpp>
#include <string>

namespace strata::mapping {

inline constexpr std::uint32_t kMapFormatVersion = 1;

/// Serialises the map into the bytes of a .mls file.
std::string encode_map(const MlsMap& map);

/// Parses the bytes of a .mls file. `name` is used in error messages.
/// @throws data::ParseError naming `name` and the byte offset on a wrong magic, version, size,
/// checksum or an inconsistent body.
MlsMap decode_map(const std::string& bytes, const std::string& name);

/// Writes `map` to `path` atomically (temporary file, fsync, rename).
void save_map(const std::string& path, const MlsMap& map);

/// @throws data::ParseError as decode_map; std::runtime_error when the file cannot be read.
MlsMap load_map(const std::string& path);

}  // namespace strata::mapping
