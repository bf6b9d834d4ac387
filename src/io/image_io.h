#pragma once
// Reading and writing single images: 8-bit RGB colour, 16-bit depth, 8/16-bit labels (PNG via
// OpenCV), float images (EXR via OpenEXR). Every reader checks what it decodes and throws
// InputError(path, problem) for a missing, empty, truncated or corrupt file or a wrong bit depth.
#include <cstdint>
#include <filesystem>

#include "core/image.h"

namespace t3d::io {

// Colour (PNG, JPEG, PPM, TIFF, ...) as 8-bit RGB. 16-bit colour is reduced to 8 bits (>> 8).
Image<Rgb8> read_color(const std::filesystem::path& path);
// A 16-bit single-channel image (PNG, TIFF, PGM), returned unchanged. Rejects 8-bit or colour.
Image<std::uint16_t> read_u16(const std::filesystem::path& path);
// An 8-bit single-channel image (labels).
Image<std::uint8_t> read_u8(const std::filesystem::path& path);
// A single-channel float EXR (channel "Z", or "Y" / "R" / the only channel).
Image<float> read_exr(const std::filesystem::path& path);

// Writers; the format is taken from the extension (.png; .exr for floats). Throw on failure.
void write_color(const std::filesystem::path& path, const Image<Rgb8>& image);
void write_u16(const std::filesystem::path& path, const Image<std::uint16_t>& image);
void write_u8(const std::filesystem::path& path, const Image<std::uint8_t>& image);
// Single-channel 32-bit float EXR, channel "Z" (depth) or "Y" (alpha), ZIP compression.
void write_exr(const std::filesystem::path& path, const Image<float>& image, const char* channel = "Z");

// Checks that a path exists and is a non-empty regular file (InputError otherwise).
void require_file(const std::filesystem::path& path);

}  // namespace t3d::io
