#pragma once
/// A table opened for prediction on the workstation: it owns the .augtab bytes that its view
/// reads in place, so it is held by pointer and never copied or moved.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "auger/estimator/estimator.hpp"
#include "auger/estimator/table.hpp"

namespace auger {

class LoadedModel {
 public:
  /// Opens `table` (effects in its metadata included). Throws TableError naming `source`.
  LoadedModel(Table table, const std::string& source);
  LoadedModel(const LoadedModel&) = delete;
  LoadedModel& operator=(const LoadedModel&) = delete;

  /// Loads a CSV or .augtab file and opens it.
  static std::unique_ptr<LoadedModel> load(const std::string& path);

  const Table& table() const { return table_; }
  const TableView& view() const { return view_; }
  const Estimator& estimator() const { return estimator_; }

 private:
  Table table_;
  std::vector<std::uint8_t> blob_;
  TableView view_;
  Estimator estimator_;
};

}  // namespace auger
