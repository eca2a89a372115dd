// A table opened for prediction on the workstation (loaded_model.hpp): the table encoded into
// the .augtab bytes it owns, its view and estimator opened on them, or a TableError.
#include "auger/estimator/loaded_model.hpp"

namespace auger {

LoadedModel::LoadedModel(Table table, const std::string& source)
    : table_(std::move(table)), blob_(encode_augtab(table_)) {
  Status s = view_.open(blob_.data(), blob_.size());
  if (s == Status::kOk) s = estimator_.open(&view_);
  if (s != Status::kOk) throw TableError(source + ": " + status_message(s));
}

std::unique_ptr<LoadedModel> LoadedModel::load(const std::string& path) {
  return std::make_unique<LoadedModel>(load_table(path), path);
}

}  // namespace auger
