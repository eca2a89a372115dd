// Runs a fuzz target on its seed corpus and on deterministic mutations of it, with whatever
// compiler builds the project (libFuzzer itself needs clang: see run.sh). Fast: a unit test.
#include <doctest/doctest.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);
extern std::size_t auger_fuzz_accepted;  // inputs the target's parser accepted

// The share of mutants that must still parse, per mille: 50 unless a target's reader is strict
// enough that most single edits make a file invalid (the plant file, the measured CSV, a DEM
// checkpoint).
#ifndef AUGER_FUZZ_MIN_ACCEPTED_PERMILLE
#define AUGER_FUZZ_MIN_ACCEPTED_PERMILLE 50
#endif

TEST_CASE("the fuzz target survives its corpus and mutations of it") {
  std::vector<std::string> seeds;
  std::vector<bool> findings;  // crash-*: a past finding, kept to show it is handled, maybe refused
  for (const auto& entry : std::filesystem::directory_iterator(AUGER_FUZZ_CORPUS)) {
    std::ifstream f(entry.path(), std::ios::binary);
    seeds.emplace_back(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
    findings.push_back(entry.path().filename().string().rfind("crash-", 0) == 0);
  }
  REQUIRE(!seeds.empty());
  const unsigned seed = 4242u;
  MESSAGE("mutation seed " << seed);
  std::mt19937 rng(seed);
  const char kAlphabet[] = "0123456789ABCDEFabcdef#.()_ RrTM|@+-:;\"\n[],mVBOSG_";
  std::size_t runs = 0, mutants_accepted = 0;
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    const std::string& s = seeds[i];
    // Every seed but a past finding is a valid input: the parser accepts it.
    const std::size_t before = auger_fuzz_accepted;
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(s.data()), s.size());
    if (!findings[i]) CHECK(auger_fuzz_accepted == before + 1);
    const std::size_t before_mutants = auger_fuzz_accepted;
    for (int k = 0; k < 1500; ++k) {
      std::string m = s;
      const int edits = 1 + static_cast<int>(rng() % 8);
      for (int e = 0; e < edits; ++e) {
        const std::size_t pos = m.empty() ? 0 : rng() % m.size();
        switch (rng() % 4) {
          case 0:
            if (!m.empty()) m[pos] = kAlphabet[rng() % (sizeof kAlphabet - 1)];
            break;
          case 1:
            m.insert(pos, 1, static_cast<char>(rng() % 256));
            break;
          case 2:
            if (!m.empty()) m.erase(pos, 1 + rng() % 4);
            break;
          default:
            m = m.substr(0, pos);
            break;
        }
      }
      LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(m.data()), m.size());
      ++runs;
    }
    mutants_accepted += auger_fuzz_accepted - before_mutants;
  }
  // The mutations reach both sides of the parser: some still parse, some are rejected (a target
  // that rejects everything, or a parser that accepts anything, fails here).
  MESSAGE(mutants_accepted << " of " << runs << " mutants accepted");
  CHECK(runs == seeds.size() * 1500);
  CHECK(mutants_accepted * 1000 > runs * AUGER_FUZZ_MIN_ACCEPTED_PERMILLE);
  CHECK(mutants_accepted < runs);
}
