#pragma once
/// @file utf8.hpp
/// Well-formed UTF-8 (Unicode 15, table 3-7): what pemo accepts as text in the files it reads.
/// Names and values from those files end up in JSON (summary.json, `pemo inspect`, plugin
/// parameters), whose writer throws on invalid bytes; checking on input names the line instead.

#include <cstddef>
#include <string>
#include <string_view>

namespace pemo {

/// Length [bytes] of the well-formed UTF-8 sequence that starts at @p text[i] (1 for ASCII), or
/// 0 if none starts there. @p i < text.size().
std::size_t utf8SequenceLength(std::string_view text, std::size_t i);

/// Offset [bytes] of the first byte of @p text that does not start a well-formed UTF-8
/// sequence (stray continuation bytes, overlong forms, surrogates, code points past U+10FFFF,
/// sequences cut off by the end), or std::string_view::npos if the whole text is well formed.
std::size_t firstInvalidUtf8(std::string_view text);

/// Empty if @p text is well-formed UTF-8; otherwise where it is not, for an error message:
/// "LINE: byte 0xNN is not valid UTF-8" (lines counted from 1).
std::string utf8Problem(std::string_view text);

}  // namespace pemo
