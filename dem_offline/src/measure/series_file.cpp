// Block means and batch-mean statistics of a time-series CSV written by either DEM code.
#include "auger/dem/measure/series_file.hpp"
#include "auger/dem/errors.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace auger::dem {

namespace {

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) out.push_back(cell);
  return out;
}

bool parse_number(const std::string& s, double& v) {
  const char* b = s.c_str();
  char* e = nullptr;
  v = std::strtod(b, &e);
  while (e && (*e == ' ' || *e == '\r')) ++e;
  return e != b && e && *e == '\0';
}

}  // namespace

const SeriesColumnStats& SeriesFileStats::column(const std::string& name) const {
  for (const auto& c : columns)
    if (c.name == name) return c;
  throw std::out_of_range("series has no column '" + name + "'");
}

SeriesFileStats analyse_series_csv(const std::string& path, double from_s, double block_s, std::size_t batches) {
  if (!(block_s > 0.0)) throw BadInput<std::invalid_argument>("series: block length must be > 0");
  std::ifstream in(path);
  if (!in) throw IoFailure(path + ": cannot open");
  std::string line;
  int line_no = 0;
  std::vector<std::string> header;
  std::vector<std::size_t> numeric;  // analysed columns
  std::size_t t_col = 0;
  std::vector<std::vector<double>> blocks;  // [column][block]
  std::vector<double> sum;
  std::size_t in_block = 0;
  long long block = -1;
  SeriesFileStats st;
  auto close_block = [&] {
    if (in_block == 0) return;
    for (std::size_t c = 0; c < sum.size(); ++c) blocks[c].push_back(sum[c] / static_cast<double>(in_block));
    sum.assign(sum.size(), 0.0);
    in_block = 0;
  };
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#' || line == "\r") continue;
    const auto cells = split_csv(line);
    const std::string where = path + ":" + std::to_string(line_no);
    if (header.empty()) {
      header = cells;
      for (auto& h : header)
        if (!h.empty() && h.back() == '\r') h.pop_back();
      bool found = false;
      for (std::size_t c = 0; c < header.size(); ++c)
        if (header[c] == "t_s") { t_col = c; found = true; }
      if (!found) throw BadInput<std::runtime_error>(where + ": no t_s column in the header");
      continue;
    }
    if (cells.size() != header.size())
      throw BadInput<std::runtime_error>(where + ": " + std::to_string(cells.size()) + " fields, the header has " +
                                         std::to_string(header.size()));
    if (numeric.empty() && blocks.empty()) {
      double v;
      for (std::size_t c = 0; c < cells.size(); ++c)
        if (c != t_col && parse_number(cells[c], v)) numeric.push_back(c);
      blocks.assign(numeric.size(), {});
      sum.assign(numeric.size(), 0.0);
      for (std::size_t c : numeric) st.columns.push_back({header[c], {}, 0.0});
    }
    double t;
    if (!parse_number(cells[t_col], t) || !std::isfinite(t))
      throw BadInput<std::runtime_error>(where + ": t_s is not a number");
    if (t < from_s) continue;
    // A row at a block's end belongs to it.
    const auto b = static_cast<long long>(std::ceil((t - from_s) / block_s - 1e-9)) - 1;
    if (b != block) {
      close_block();
      block = b;
    }
    for (std::size_t k = 0; k < numeric.size(); ++k) {
      double v;
      if (!parse_number(cells[numeric[k]], v) || !std::isfinite(v))
        throw BadInput<std::runtime_error>(where + ": '" + header[numeric[k]] + "' is not a finite number");
      sum[k] += v;
    }
    if (st.rows == 0) st.from_s = t;
    st.to_s = t;
    ++in_block;
    ++st.rows;
  }
  close_block();
  st.blocks = blocks.empty() ? 0 : blocks[0].size();
  if (st.blocks < 2 * std::max<std::size_t>(batches, 1))
    throw BadInput<std::runtime_error>(path + ": " + std::to_string(st.blocks) + " blocks of " + std::to_string(block_s) +
                                       " s after t = " + std::to_string(from_s) + " s, fewer than 2 x " +
                                       std::to_string(batches) + " batches");
  for (std::size_t k = 0; k < numeric.size(); ++k) {
    const std::vector<double>& x = blocks[k];
    st.columns[k].stats = batch_means(x, batches);
    const std::size_t h = x.size() / 2;
    const SeriesStats a = batch_means(std::vector<double>(x.begin(), x.begin() + h), batches / 2);
    const SeriesStats b = batch_means(std::vector<double>(x.begin() + h, x.begin() + 2 * h), batches / 2);
    const double se = std::sqrt(a.stderr_ * a.stderr_ + b.stderr_ * b.stderr_);
    st.columns[k].drift_z = se > 0.0 ? (b.mean - a.mean) / se : 0.0;
  }
  return st;
}

}  // namespace auger::dem
