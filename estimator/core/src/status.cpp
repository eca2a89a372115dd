// The English text of each status code of the estimator core (status.hpp): the query path never
// throws, so the commands, the logger and auger_fw_status_text print these at the edges.
#include "auger/status.hpp"

namespace auger {

const char* status_message(Status status) {
  switch (status) {
    case Status::kOk: return "ok";
    case Status::kTruncated: return "truncated: the data is shorter than its header says";
    case Status::kBadMagic: return "wrong magic: not an .augtab table";
    case Status::kBadVersion: return "unsupported .augtab format version";
    case Status::kBadChecksum: return "corrupt: CRC-32 mismatch";
    case Status::kBadLayout: return "corrupt: inconsistent sizes or offsets";
    case Status::kTooManyAxes: return "no axes, or more axes than the build allows";
    case Status::kTooManyChannels: return "too many channels";
    case Status::kNotMonotonic: return "axis values are not strictly increasing";
    case Status::kNonFinite: return "NaN or infinite value in the table";
    case Status::kMissingAxis: return "a required axis (D, d, s, n) is missing";
    case Status::kMissingChannel: return "a required channel (Q, P) is missing";
    case Status::kBadUnit: return "unknown unit";
    case Status::kBadEffect: return "unreadable effect in the metadata";
    case Status::kOutOfRange: return "outside the table's grid";
    case Status::kBadArgument: return "invalid argument";
    case Status::kUnreachable: return "required flow not reachable within the speed limits";
    case Status::kBadMetadata: return "bulk_density_kg_m3 in the metadata is not a number within 10 .. 20000 kg/m3";
  }
  return "unknown status";
}

}  // namespace auger
