// A 5x7 pixel bitmap font for labels in the report's figures: digits, upper-case letters (lower
// case is drawn as upper case) and the signs a plot label needs. ROS-free; no font library.
#pragma once

#include <array>
#include <cstdint>

namespace pdr_launch {

// Rows top to bottom, bit 4 = leftmost column. Characters without a glyph come back blank.
const std::array<uint8_t, 7>& glyph5x7(char c);

constexpr int kGlyphWidth = 5;
constexpr int kGlyphHeight = 7;
constexpr int kGlyphAdvance = 6;  // width plus one column of space

}  // namespace pdr_launch
