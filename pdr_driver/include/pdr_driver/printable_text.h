// Text from a file or the command line as the suite's messages show it: a binary file given as
// a recording (a gzip, a PNG) must not put control bytes or NULs on the user's terminal, and a
// whole line without a line end must not fill it. ROS-free.
#pragma once

#include <cstddef>
#include <string>

namespace pdr_driver {

// `text` with every byte outside printable ASCII (0x20..0x7e) written as an escape: \r, \t, \n,
// else \xHH (the '\r' of a value cut from a CRLF file, a binary file's bytes, also the bytes of
// UTF-8 text); longer than `max_bytes` bytes, its first `max_bytes` followed by "...". The
// caller puts the quotes around it.
std::string printable(const std::string& text, std::size_t max_bytes = std::string::npos);

// How much of a line or field read from a file a reader's error quotes.
constexpr std::size_t kQuotedBytes = 60;

}  // namespace pdr_driver
