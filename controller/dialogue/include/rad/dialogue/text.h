// Text handling shared by training and parsing: normalisation, tokens, and input checks.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace rad::dialogue {

// Lower-cases ASCII letters, drops apostrophes (so "can't" and "cant" meet), turns other
// punctuation and whitespace into single spaces, and trims. Non-ASCII bytes are kept.
std::string Normalise(std::string_view text);

// Lower-cases ASCII letters only; every other byte (UTF-8 included) is kept as it is.
std::string AsciiLower(std::string_view text);

// Splits normalised text at spaces.
std::vector<std::string_view> Tokens(std::string_view normalised);

// True when `text` is well-formed UTF-8 (no overlongs, no surrogates, nothing above U+10FFFF).
bool IsValidUtf8(std::string_view text);

// Why a line of user input cannot be classified, or empty when it can: too long (more than
// `max_bytes`), not UTF-8, or carrying control characters (tab is allowed).
std::string CheckUserText(std::string_view text, std::size_t max_bytes = 2000);

}  // namespace rad::dialogue
