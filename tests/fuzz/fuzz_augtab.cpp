// libFuzzer target: the .augtab readers, as a controller loads a table (TableView::open, then
// Estimator::open and a clamped prediction) and as the workstation does (parse_augtab, the
// owning loader). Any input must be refused with a status or a TableError, never crash; what
// the loader takes, the view takes too, and it encodes and reads back to the same table.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "auger/estimator/estimator.hpp"
#include "auger/estimator/table.hpp"
#include "auger/estimator/table_view.hpp"

// Inputs the view opened: the seed test checks that the target does more than reject.
std::size_t auger_fuzz_accepted = 0;

namespace {

bool same_table(const auger::Table& a, const auger::Table& b) {
  if (a.axes.size() != b.axes.size() || a.channels.size() != b.channels.size() || a.values != b.values) return false;
  for (std::size_t i = 0; i < a.axes.size(); ++i)
    if (a.axes[i].name != b.axes[i].name || a.axes[i].unit != b.axes[i].unit || a.axes[i].values != b.axes[i].values)
      return false;
  for (std::size_t i = 0; i < a.channels.size(); ++i)
    if (a.channels[i].name != b.channels[i].name || a.channels[i].unit != b.channels[i].unit) return false;
  return a.metadata == b.metadata;
}

// Every reader over one blob; true when the view opened it.
bool check(const std::uint8_t* data, std::size_t size) {
  auger::TableView view;
  const auger::Status status = view.open(data, size);
  bool loaded = false;
  try {
    const auger::Table t = auger::parse_augtab(data, size, "fuzz.augtab");
    loaded = true;
    const std::vector<std::uint8_t> again = auger::encode_augtab(t);
    if (!same_table(t, auger::parse_augtab(again.data(), again.size(), "again.augtab"))) std::abort();
  } catch (const auger::TableError&) {
    if (loaded) std::abort();  // a table the loader took must encode and read back
  }
  if (status != auger::Status::kOk) {
    if (view.is_open() || loaded) std::abort();
    return false;
  }
  if (view.blob_size() > size || view.point_count() == 0) std::abort();
  for (std::size_t a = 0; a < view.axis_count(); ++a) {
    if (std::strlen(view.axis_name(a)) >= auger::kNameBytes || std::strlen(view.axis_unit(a)) >= auger::kUnitBytes)
      std::abort();
    if (!(view.axis_low(a) <= view.axis_high(a))) std::abort();
  }
  const char* value = nullptr;
  std::size_t length = 0;
  if (view.metadata_value("L_m", &value, &length) && value + length > view.metadata() + view.metadata_size())
    std::abort();
  double length_m = 0.0;
  (void)auger::table_length_m(view, &length_m);
  // The controller's path: the estimator over the view, queried below, inside and above the grid.
  auger::Estimator est;
  if (est.open(&view) == auger::Status::kOk) {
    for (const double scale : {0.0, 0.1, 1e3}) {
      auger::Query q;
      q.outer_diameter_m = q.shaft_diameter_m = q.pitch_m = scale;
      q.speed_rad_s = 100.0 * scale;
      for (double& x : q.extra) x = scale;
      q.hours = q.time_s = scale;
      auger::Prediction p;
      (void)est.predict(q, auger::OutOfRange::kClamp, &p);
      (void)est.efficiency(q, p);
    }
  }
  return true;
}

std::uint32_t u32_at(const std::uint8_t* p) {
  std::uint32_t v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  bool accepted = check(data, size);
  // A mutation almost never keeps the CRC right, which would stop every input at the checksum:
  // the same bytes with the CRC set right reach the layout and value checks behind it.
  if (size >= auger::kAugtabHeaderBytes) {
    const std::uint32_t total = u32_at(data + 28);
    if (total >= auger::kAugtabHeaderBytes && total <= size) {
      std::vector<std::uint8_t> fixed(data, data + size);
      std::memset(fixed.data() + 40, 0, 4);
      const std::uint32_t crc = auger::crc32_update(0, fixed.data(), total);
      std::memcpy(fixed.data() + 40, &crc, sizeof crc);
      if (std::memcmp(fixed.data() + 40, data + 40, 4) != 0) accepted = check(fixed.data(), fixed.size()) || accepted;
    }
  }
  if (accepted) ++auger_fuzz_accepted;
  return 0;
}
