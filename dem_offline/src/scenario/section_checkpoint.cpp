// The periodic-section runner's state in a checkpoint's user bytes (section_checkpoint.hpp),
// written and read back with a tag that refuses another scenario's checkpoint.
#include "scenario/section_checkpoint.hpp"

#include <stdexcept>
#include <vector>

#include "auger/dem/core/checkpoint.hpp"

namespace auger::dem {

namespace {

constexpr std::uint32_t kSectionTag = 0x53454331u;  // "SEC1"

}  // namespace

std::string save_section_checkpoint(const SectionCheckpoint& ck, const FillProfile& fill, const VelocityField& vel) {
  ByteWriter w;
  w.put(kSectionTag);
  w.put(ck.pour.mass_kg);
  w.put<std::uint64_t>(ck.pour.particles);
  w.put<std::int32_t>(ck.pour.layers);
  w.put<std::uint8_t>(ck.pour.complete ? 1 : 0);
  w.put(ck.pour.simulated_s);
  w.put(ck.start_s);
  w.put(ck.csv_bytes);
  w.put_vector(fill.mass_sum());
  w.put_vector(fill.volume_sum());
  w.put<std::uint64_t>(fill.samples());
  w.put_vector(vel.vx_sum());
  w.put_vector(vel.visits());
  w.put<std::uint64_t>(vel.samples());
  ck.log.save(w);
  return w.bytes();
}

SectionCheckpoint load_section_checkpoint(const std::string& bytes, const std::string& file, FillProfile& fill,
                                          VelocityField& vel) {
  ByteReader r(bytes, file);
  SectionCheckpoint ck;
  if (bytes.empty() || r.get<std::uint32_t>("runner tag") != kSectionTag)
    r.fail("not a periodic section's checkpoint (no section run state in it)");
  ck.pour.mass_kg = r.get<double>("poured mass");
  ck.pour.particles = static_cast<std::size_t>(r.get<std::uint64_t>("poured particles"));
  ck.pour.layers = r.get<std::int32_t>("pour layers");
  ck.pour.complete = r.get<std::uint8_t>("pour complete") != 0;
  ck.pour.simulated_s = r.get<double>("pour time");
  ck.start_s = r.get<double>("start time");
  ck.csv_bytes = r.get<std::uint64_t>("series length");
  std::vector<double> a, b;
  r.get_vector(a, "fill mass", fill.mass_sum().size());
  r.get_vector(b, "fill volume", fill.volume_sum().size());
  fill.set_sums(std::move(a), std::move(b), static_cast<std::size_t>(r.get<std::uint64_t>("fill samples")));
  r.get_vector(a, "velocity sums", vel.vx_sum().size());
  r.get_vector(b, "velocity visits", vel.visits().size());
  vel.set_sums(std::move(a), std::move(b), static_cast<std::size_t>(r.get<std::uint64_t>("velocity samples")));
  ck.log.load(r, kSectionChannels);
  if (!r.at_end()) r.fail("unread bytes after the section run state");
  return ck;
}

}  // namespace auger::dem
