#pragma once
/// Reading files that may be gzip-compressed (zlib).
#include <string>

namespace auger::dem {

/// The whole content of a file, decompressed when it starts with the gzip magic bytes.
/// Throws std::runtime_error naming the file: IoFailure when it cannot be opened, BadInput when
/// it cannot be decompressed (errors.hpp).
std::string read_file_maybe_gzip(const std::string& path);

}  // namespace auger::dem
