#pragma once
/// The plant page's view of a logger database: read-only SQLite queries that answer the JSON
/// API (samples downsampled per series, events, status with table provenance, diagnosis and bus
/// statistics) and the live updates (rows added since the last poll). Not thread-safe: the
/// server calls it from one worker thread, never from the I/O thread, so a slow query never
/// holds up the logger's event loop. Throws StoreError when the file is not a logger database.
#include <cstdint>
#include <memory>
#include <string>

#include "auger/logger/web/request.hpp"

struct sqlite3;

namespace auger::logger::web {

struct PlantDataOptions {
  std::string diagnosis_path;  ///< a diagnosis result (auger diagnose --json); "" to look in the plant keys
  std::string table_path;      ///< overrides the plant key `table` for the provenance
  double status_cache_s = 1.0; ///< status is recomputed at most this often
};

/// One poll's new rows, as the data lines of server-sent events ("" when none).
struct PlantUpdate {
  std::string samples_json;  ///< {"columns":[...],"rows":[[t_s,...],...]}
  std::string events_json;   ///< {"events":[{"t_s","kind","detail"},...]}
};

class PlantData {
 public:
  /// Opens `db_path` read-only (SQLITE_OPEN_READONLY: no endpoint can change the store).
  PlantData(const std::string& db_path, const PlantDataOptions& options);
  ~PlantData();
  PlantData(const PlantData&) = delete;
  PlantData& operator=(const PlantData&) = delete;

  /// /api/samples: every served series over the range, min/max-downsampled to max_points.
  std::string samples_json(const RangeQuery& range);
  /// /api/events: the latest `limit` events in the range, oldest first.
  std::string events_json(const RangeQuery& range);
  /// /api/status; `live_json` (an object, or "") is added as bus.live.
  std::string status_json(const std::string& live_json);
  /// Rows added since the previous call; the first call only marks where the store ends.
  PlantUpdate poll();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Series served by /api/samples and the stream, in column order.
extern const char* const kServedSeries[];
extern const std::size_t kServedSeriesCount;

}  // namespace auger::logger::web
