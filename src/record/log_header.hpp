// The log's header block (docs/recording.md "Header"): what the recorder
// writes first and the reader checks first. Internal to the record library.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "cadmus/record/log_reader.hpp"

namespace cadmus::record::detail {

// The whole block: magic, version, flags, body length, body, CRC-32.
[[nodiscard]] std::vector<unsigned char> encode_header(const LogHeader& header);

// The body (after the 16-byte preamble, which starts at offset 0). Throws
// cadmus::Error "<context>: ... at offset N" for a field that does not fit,
// an unknown kind or type, or bytes left over.
[[nodiscard]] LogHeader decode_header_body(const unsigned char* body, std::size_t size,
                                           const std::string& context);

}  // namespace cadmus::record::detail
