// Printable text from untrusted bytes: what an error line quotes from an input file (or names it by)
// must not carry terminal control sequences, carriage returns or broken UTF-8.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace relievo {

/// The text with every byte that would not print as itself escaped as `\xNN` (two upper-case hex
/// digits): control bytes (below 0x20, and 0x7f) including tab, CR and LF, and every byte that is not
/// part of a well-formed UTF-8 sequence (overlong forms, surrogates, code points above U+10FFFF, C1
/// controls U+0080..U+009F). Printable ASCII and valid UTF-8 pass unchanged, backslashes included, so
/// escaping twice gives the same text as escaping once.
std::string printable(std::string_view text);

/// printable() of at most @p max_bytes bytes of @p text, with "..." appended when it was cut (never
/// inside a UTF-8 sequence): for quoting a token of a file in a message.
std::string printable_excerpt(std::string_view text, size_t max_bytes = 40);

}  // namespace relievo
