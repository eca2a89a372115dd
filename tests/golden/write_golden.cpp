// dem_golden_write: regenerates the golden files of tests/golden (README.md) from this engine: one
// table per contact law and the short REF-160 digest. Run it only for a deliberate change of results.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "auger/dem/scenario/ref160.hpp"
#include "contact_golden.hpp"
#include "ref160_golden.hpp"

namespace {

using namespace auger::test::golden;

constexpr const char* kUsage =
    "usage: dem_golden_write --update-golden DIR --commit HASH [--only contact|ref160]\n"
    "  writes DIR/contact/<law>.csv and DIR/ref160_short.txt; HASH is the source revision, from\n"
    "  git rev-parse --short HEAD at generation time (the REF-160 case: $AUGER_REF160_DIR, else found\n"
    "  next to the program or the current folder)\n";

void write_contact(const std::string& dir, const std::string& commit) {
  std::filesystem::create_directories(dir + "/contact");
  for (const LawGolden& g : contact_goldens()) {
    const std::vector<Variant> variants = engine_variants(golden_coefficients(g));
    const Table t = contact_table(g, variants.front(), commit);
    const std::string path = dir + "/contact/" + g.law + ".csv";
    write_table(path, t);
    std::printf("%s: %zu rows (%s)\n", path.c_str(), t.rows.size(), variant_name(variants.front()).c_str());
  }
}

void write_ref160(const std::string& dir, const std::string& commit) {
  std::filesystem::create_directories(dir);
  const std::string case_dir = auger::dem::find_ref160_dir();
  std::vector<Digest> digests;
  for (int threads : kRef160Threads) {
    // Twice: a digest that is not the same run to run is no golden.
    const Digest a = ref160_digest(case_dir, threads), b = ref160_digest(case_dir, threads);
    if (a != b) throw std::runtime_error("REF-160 on " + std::to_string(threads) + " threads differs run to run");
    digests.push_back(a);
  }
  const std::string path = dir + "/ref160_short.txt";
  write_table(path, ref160_table(digests, commit));
  std::printf("%s: %zu quantities on %zu thread counts\n", path.c_str(), digests.front().size(), digests.size());
}

}  // namespace

int main(int argc, char** argv) {
  std::string dir, commit, only;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    const bool has_value = k + 1 < argc;
    if (a == "--update-golden" && has_value)
      dir = argv[++k];
    else if (a == "--commit" && has_value)
      commit = argv[++k];
    else if (a == "--only" && has_value)
      only = argv[++k];
    else {
      std::fprintf(stderr, "dem_golden_write: unknown or incomplete option '%s'\n%s", a.c_str(), kUsage);
      return 2;
    }
  }
  if (dir.empty() || commit.empty() || (!only.empty() && only != "contact" && only != "ref160")) {
    std::fprintf(stderr, "%s", kUsage);
    return 2;
  }
  try {
    if (only.empty() || only == "contact") write_contact(dir, commit);
    if (only.empty() || only == "ref160") write_ref160(dir, commit);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dem_golden_write: %s\n", e.what());
    return 1;
  }
  return 0;
}
