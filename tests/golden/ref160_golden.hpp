#pragma once
// The short REF-160 golden (README.md): a digest of a few hundred steps from the shared start
// state on 1 and on 2 threads, and the table it is stored as (ref160_short.txt).
#include <string>
#include <utility>
#include <vector>

#include "golden_file.hpp"

namespace auger::test::golden {

/// Steps of the short run: about a second of CPU per thread count in Release.
constexpr int kRef160Steps = 200;
/// The thread counts of the digest: the pair-force reduction differs between them, so their
/// numbers differ; each is the same run to run.
constexpr int kRef160Threads[] = {1, 2};

/// The digest of one run, as named numbers (sums over all particles in id order, the screw's
/// load, the kinetic energy, the contact count).
using Digest = std::vector<std::pair<std::string, double>>;

/// Runs REF-160 (make_ref160 with its defaults: 50 rpm, its timestep and materials, CDT, energy
/// off) from the start state in case_dir on `threads` threads for kRef160Steps steps.
Digest ref160_digest(const std::string& case_dir, int threads);

/// The golden table: one row per quantity, one column per thread count, with provenance.
Table ref160_table(const std::vector<Digest>& digests, const std::string& commit);

}  // namespace auger::test::golden
