#pragma once
/// Status codes of the estimator core: the query path never throws.

namespace auger {

enum class Status : int {
  kOk = 0,
  kTruncated,        ///< blob shorter than its header says
  kBadMagic,         ///< not an .augtab blob
  kBadVersion,       ///< format version this build cannot read
  kBadChecksum,      ///< CRC-32 mismatch: corrupt data
  kBadLayout,        ///< offsets or sizes inconsistent
  kTooManyAxes,      ///< no axes, or more axes than limits.hpp allows
  kTooManyChannels,  ///< more channels than limits.hpp allows
  kNotMonotonic,     ///< axis values not strictly increasing
  kNonFinite,        ///< NaN or infinity in the table
  kMissingAxis,      ///< a required axis (D, d, s, n) is absent
  kMissingChannel,   ///< a required channel (Q, P) is absent
  kBadUnit,          ///< an axis or channel has a unit that cannot be converted
  kBadEffect,        ///< an effect line in the metadata cannot be read
  kOutOfRange,       ///< query outside the grid and clamping not asked for
  kBadArgument,      ///< a caller passed an invalid argument
  kUnreachable,      ///< the required flow cannot be delivered within the limits
  kBadMetadata,      ///< a metadata value the core reads (bulk_density_kg_m3) is not a number in range
};

/// Short English description of a status, for messages at the edges.
const char* status_message(Status status);

}  // namespace auger
