#pragma once
// Reading a user's input file (scenario, mission plan, parameter file) whole, with limits: a path that names a
// directory, a device that never ends (/dev/zero) or a file far beyond any real input is a ConfigError naming the
// file, never an exhausted memory or a hang.
#include <cstddef>
#include <string>
#include <string_view>

namespace skyweave {

/// Input files beyond this are refused: the largest shipped scenario or plan is a few kB.
inline constexpr size_t kMaxInputFileBytes = size_t{16} << 20;

/// The file's bytes. `what` names the kind of file in errors ("scenario file", "mission file", ...).
/// Throws ConfigError("<path>: cannot open <what>: <reason>" / "... is larger than 16 MiB" / "... is a directory").
std::string read_text_file(const std::string& path, std::string_view what, size_t max_bytes = kMaxInputFileBytes);

/// The offset of the first byte that does not belong to a well-formed UTF-8 sequence (overlong forms, surrogates and
/// code points above U+10FFFF included, per RFC 3629 section 4), or npos when `text` is valid UTF-8.
size_t find_invalid_utf8(std::string_view text);

}  // namespace skyweave
