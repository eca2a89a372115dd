// The workstation's owning table (table.hpp): CSV and .augtab read, checked and written, shards
// merged onto one grid, and the text of `auger table info`. Errors: TableError, file and line.
#include "auger/estimator/table.hpp"

#include "auger/estimator/effects.hpp"
#include "auger/estimator/efficiency.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace auger {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> split(std::string_view s, char sep) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= s.size(); ++i) {
    if (i == s.size() || s[i] == sep) {
      out.push_back(trim(s.substr(start, i - start)));
      start = i + 1;
    }
  }
  return out;
}

[[noreturn]] void fail(const std::string& source, std::size_t line, const std::string& what) {
  std::ostringstream msg;
  msg << source;
  if (line > 0) msg << ":" << line;
  msg << ": " << what;
  throw TableError(msg.str());
}

constexpr const char* kRequiredAxes[] = {"D_mm", "d_mm", "s_mm", "n_rpm"};
constexpr const char* kRequiredChannels[] = {"Q_tph", "P_kW"};

void put_u32(std::vector<std::uint8_t>& b, std::size_t at, std::uint32_t v) {
  std::memcpy(b.data() + at, &v, sizeof v);
}

void put_u64(std::vector<std::uint8_t>& b, std::size_t at, std::uint64_t v) {
  std::memcpy(b.data() + at, &v, sizeof v);
}

void put_text(std::vector<std::uint8_t>& b, std::size_t at, const std::string& s) {
  std::memcpy(b.data() + at, s.data(), s.size());
}

std::string describe_point(const Table& t, const std::vector<std::size_t>& index) {
  std::ostringstream s;
  for (std::size_t a = 0; a < t.axes.size(); ++a)
    s << (a ? ", " : "") << t.axes[a].name << "=" << format_number(t.axes[a].values[index[a]]);
  return s.str();
}

}  // namespace

std::size_t Table::point_count() const {
  std::size_t n = axes.empty() ? 0 : 1;
  for (const TableAxis& a : axes) n *= a.values.size();
  return n;
}

std::size_t Table::flat_index(const std::vector<std::size_t>& index) const {
  std::size_t flat = 0;
  for (std::size_t a = 0; a < axes.size(); ++a) flat = flat * axes[a].values.size() + index[a];
  return flat;
}

int Table::find_axis(std::string_view name) const {
  for (std::size_t a = 0; a < axes.size(); ++a)
    if (axes[a].name == name) return static_cast<int>(a);
  return -1;
}

int Table::find_channel(std::string_view name) const {
  for (std::size_t c = 0; c < channels.size(); ++c)
    if (channels[c].name == name) return static_cast<int>(c);
  return -1;
}

std::string Table::meta(std::string_view key, std::string_view fallback) const {
  for (const auto& kv : metadata)
    if (kv.first == key) return kv.second;
  return std::string(fallback);
}

void Table::set_meta(std::string_view key, std::string_view value) {
  for (auto& kv : metadata) {
    if (kv.first == key) {
      kv.second = std::string(value);
      return;
    }
  }
  metadata.emplace_back(std::string(key), std::string(value));
}

std::string unit_of_column(std::string_view name) {
  // Longest first, so that "rad_s" wins over "s".
  static const char* const kKnown[] = {"kWh_per_t", "rad_s", "kg_m3", "kg_s", "N_m", "rpm",
                                       "tph",       "deg",   "kW",    "mm",   "Pa",  "m",
                                       "W",         "s",     "h"};
  for (const char* unit : kKnown) {
    const std::size_t n = std::strlen(unit);
    if (name.size() > n + 1 && name.substr(name.size() - n) == unit &&
        name[name.size() - n - 1] == '_')
      return unit;
  }
  return "";
}

void validate_table(const Table& t, const std::string& source) {
  if (t.axes.empty()) fail(source, 0, "table has no axes");
  if (t.axes.size() > kMaxAxes)
    fail(source, 0, "table has " + std::to_string(t.axes.size()) + " axes; at most " +
                        std::to_string(kMaxAxes) + " are supported");
  if (t.channels.empty()) fail(source, 0, "table has no channels");
  if (t.channels.size() > kMaxChannels)
    fail(source, 0, "table has " + std::to_string(t.channels.size()) + " channels; at most " +
                        std::to_string(kMaxChannels) + " are supported");
  std::vector<std::string> names;
  for (const TableAxis& a : t.axes) names.push_back(a.name);
  for (const TableChannel& c : t.channels) names.push_back(c.name);
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i].empty()) fail(source, 0, "empty column name");
    if (names[i].size() >= kNameBytes)
      fail(source, 0, "column name '" + names[i] + "' is longer than " +
                          std::to_string(kNameBytes - 1) + " characters");
    for (std::size_t j = 0; j < i; ++j)
      if (names[i] == names[j]) fail(source, 0, "column '" + names[i] + "' appears twice");
  }
  for (const char* req : kRequiredAxes)
    if (t.find_axis(req) < 0) fail(source, 0, std::string("missing axis column ") + req);
  for (const char* req : kRequiredChannels)
    if (t.find_channel(req) < 0) fail(source, 0, std::string("missing channel column ") + req);
  for (const TableAxis& a : t.axes) {
    if (a.values.empty()) fail(source, 0, "axis " + a.name + " has no values");
    for (std::size_t i = 0; i < a.values.size(); ++i) {
      if (!std::isfinite(a.values[i])) fail(source, 0, "axis " + a.name + " has a NaN or infinite value");
      if (i > 0 && !(a.values[i] > a.values[i - 1]))
        fail(source, 0, "axis " + a.name + " is not strictly increasing");
    }
  }
  if (t.values.size() != t.point_count() * t.channels.size())
    fail(source, 0, "table holds " + std::to_string(t.values.size()) + " values, its grid needs " +
                        std::to_string(t.point_count() * t.channels.size()));
  for (std::size_t i = 0; i < t.values.size(); ++i) {
    if (!std::isfinite(t.values[i])) {
      std::vector<std::size_t> index(t.axes.size());
      std::size_t flat = i / t.channels.size();
      for (std::size_t a = t.axes.size(); a-- > 0;) {
        index[a] = flat % t.axes[a].values.size();
        flat /= t.axes[a].values.size();
      }
      fail(source, 0, "NaN or infinite " + t.channels[i % t.channels.size()].name + " at " +
                          describe_point(t, index));
    }
  }
}

void check_table_values(const Table& t, const std::string& source) {
  // Effect lines of an extended model: each must read as a catalogue effect that can be.
  for (const auto& kv : t.metadata) {
    if (kv.first != "effect") continue;
    Effect e;
    if (parse_effect(kv.second.data(), kv.second.size(), &e) == Status::kOk) continue;
    std::size_t end = kv.second.find(' ');
    const std::string name = kv.second.substr(0, end);
    EffectKind kind;
    std::string why = "not 'name p=v ...' with every parameter of a catalogue effect";
    if (!effect_kind_from_name(name.data(), name.size(), &kind)) {
      why = "'" + name + "' is not a catalogue effect";
    } else {
      // Read it again without the plausibility check, to say which value cannot be.
      Effect loose;
      loose.kind = kind;
      const EffectSpec& spec = effect_spec(kind);
      bool complete = true;
      for (std::size_t i = 0; i < spec.param_count; ++i) {
        const std::string key = std::string(" ") + spec.params[i] + "=";
        const std::size_t at = (" " + kv.second).find(key);
        loose.params[i] = spec.neutral[i];
        if (at == std::string::npos && i >= spec.required_count) continue;
        if (at == std::string::npos) { complete = false; break; }
        loose.params[i] = std::strtod(kv.second.c_str() + at + key.size() - 1, nullptr);
      }
      if (complete && effect_problem(loose) != nullptr) why = effect_problem(loose);
    }
    fail(source, 0, "effect '" + kv.second + "': " + why);
  }
  // The conveyor length the power is for: a number in a range that a conveyor can have.
  for (const auto& kv : t.metadata) {
    double L = 0.0;
    if (kv.first == "L_m" && !parse_table_length_m(kv.second.data(), kv.second.size(), &L))
      fail(source, 0, "L_m: '" + kv.second + "' must be a length in m within " + format_number(kMinTableLength_m) + " .. " +
                          format_number(kMaxTableLength_m));
  }
  // The bulk density of eta_v: read as the controller reads it (read_decimal), in range.
  for (const auto& kv : t.metadata) {
    if (kv.first != "bulk_density_kg_m3") continue;
    double rho = 0.0;
    if (!read_decimal(kv.second.data(), kv.second.size(), &rho) ||
        !(rho >= kMinBulkDensity_kg_m3 && rho <= kMaxBulkDensity_kg_m3))
      fail(source, 0, "bulk_density_kg_m3: '" + kv.second + "' must be a density in kg/m3 within " +
                          format_number(kMinBulkDensity_kg_m3) + " .. " + format_number(kMaxBulkDensity_kg_m3));
  }
  const int q_channel = t.find_channel("Q_tph"), p_channel = t.find_channel("P_kW");
  for (std::size_t i = 0; i < t.values.size(); ++i) {
    const std::size_t ch = i % t.channels.size();
    if (std::isfinite(t.values[i]) && t.values[i] < 0.0 &&
        (static_cast<int>(ch) == q_channel || static_cast<int>(ch) == p_channel)) {
      std::vector<std::size_t> index(t.axes.size());
      std::size_t flat = i / t.channels.size();
      for (std::size_t a = t.axes.size(); a-- > 0;) {
        index[a] = flat % t.axes[a].values.size();
        flat /= t.axes[a].values.size();
      }
      fail(source, 0, "negative " + t.channels[ch].name + " (" + format_number(t.values[i]) + ") at " +
                          describe_point(t, index) + ": flow and power cannot be below zero");
    }
  }
}

namespace {

using CsvRows = TableRows;

}  // namespace

TableRows parse_table_rows(std::string_view text, const std::string& source) {
  // A UTF-8 byte order mark (spreadsheet exports write one) is not part of the first line.
  if (text.size() >= 3 && text.compare(0, 3, "\xEF\xBB\xBF") == 0) text.remove_prefix(3);
  CsvRows out;
  out.source = source;
  std::vector<std::string> header;
  std::string axes_meta;
  struct Raw {
    std::size_t line;
    std::vector<double> cells;
  };
  std::vector<Raw> raw;

  std::size_t line_no = 0;
  for (std::size_t pos = 0; pos <= text.size();) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = trim(text.substr(pos, end - pos));
    pos = end + 1;
    ++line_no;
    if (line.empty()) continue;
    if (line.front() == '#') {
      const std::string_view body = trim(line.substr(1));
      const std::size_t colon = body.find(':');
      if (colon == std::string_view::npos || colon == 0) continue;  // a plain comment
      const std::string key(trim(body.substr(0, colon)));
      const std::string value(trim(body.substr(colon + 1)));
      if (key == "axes") axes_meta = value;
      else out.metadata.emplace_back(key, value);
      continue;
    }
    const auto fields = split(line, ',');
    if (header.empty()) {
      out.header_line = line_no;
      for (auto f : fields) header.emplace_back(f);
      continue;
    }
    if (fields.size() != header.size())
      fail(source, line_no, "row has " + std::to_string(fields.size()) + " fields, the header (line " +
                                std::to_string(out.header_line) + ") has " + std::to_string(header.size()));
    Raw row{line_no, std::vector<double>(fields.size())};
    for (std::size_t c = 0; c < fields.size(); ++c) {
      const std::string_view f = fields[c];
      double v = 0.0;
      const auto r = std::from_chars(f.data(), f.data() + f.size(), v);
      if (f.empty() || r.ec != std::errc() || r.ptr != f.data() + f.size())
        fail(source, line_no, "column " + header[c] + ": '" + std::string(f) + "' is not a number");
      if (!std::isfinite(v))
        fail(source, line_no, "column " + header[c] + ": " + std::string(f) + " (NaN or infinite)");
      row.cells[c] = v;
    }
    raw.push_back(std::move(row));
    if (pos > text.size()) break;
  }
  if (header.empty()) fail(source, 0, "no header line (expected D_mm,d_mm,s_mm,n_rpm,Q_tph,P_kW,...)");
  const std::size_t header_line = out.header_line;

  auto column = [&](const std::string& name) -> int {
    for (std::size_t c = 0; c < header.size(); ++c)
      if (header[c] == name) return static_cast<int>(c);
    return -1;
  };
  for (std::size_t c = 0; c < header.size(); ++c)
    for (std::size_t j = 0; j < c; ++j)
      if (header[c] == header[j]) fail(source, header_line, "column '" + header[c] + "' appears twice");
  for (const char* req : kRequiredAxes)
    if (column(req) < 0) fail(source, header_line, std::string("missing column ") + req + " in the header");
  for (const char* req : kRequiredChannels)
    if (column(req) < 0) fail(source, header_line, std::string("missing column ") + req + " in the header");

  std::vector<int> axis_cols;
  if (!axes_meta.empty()) {
    for (auto name : split(axes_meta, ',')) {
      const int c = column(std::string(name));
      if (c < 0) fail(source, header_line, "axis '" + std::string(name) + "' named in '# axes:' is not a column");
      axis_cols.push_back(c);
    }
  } else {
    for (int c = 0; c < column("Q_tph"); ++c) axis_cols.push_back(c);
  }
  for (const char* req : kRequiredAxes)
    if (std::find(axis_cols.begin(), axis_cols.end(), column(req)) == axis_cols.end())
      fail(source, header_line, std::string("column ") + req + " must be an axis (before Q_tph, or in '# axes:')");
  std::vector<int> channel_cols;
  for (int c = 0; c < static_cast<int>(header.size()); ++c)
    if (std::find(axis_cols.begin(), axis_cols.end(), c) == axis_cols.end()) channel_cols.push_back(c);
  if (std::find(channel_cols.begin(), channel_cols.end(), column("Q_tph")) == channel_cols.end() ||
      std::find(channel_cols.begin(), channel_cols.end(), column("P_kW")) == channel_cols.end())
    fail(source, header_line, "Q_tph and P_kW must be channels, not axes");
  if (raw.empty()) fail(source, header_line, "no data rows");
  if (axis_cols.size() > kMaxAxes) fail(source, header_line, "more than " + std::to_string(kMaxAxes) + " axis columns");
  if (channel_cols.size() > kMaxChannels)
    fail(source, header_line, "more than " + std::to_string(kMaxChannels) + " channel columns");

  for (int c : axis_cols) out.axis_names.push_back(header[c]);
  for (int c : channel_cols) out.channel_names.push_back(header[c]);
  for (const Raw& r : raw) {
    CsvRows::Row row{r.line, {}, {}};
    for (int c : axis_cols) row.axes.push_back(r.cells[c]);
    for (int c : channel_cols) row.channels.push_back(r.cells[c]);
    out.rows.push_back(std::move(row));
  }
  return out;
}

namespace {

CsvRows rows_of_table(const Table& t, const std::string& source) {
  CsvRows out;
  out.source = source;
  out.metadata = t.metadata;
  for (const TableAxis& a : t.axes) out.axis_names.push_back(a.name);
  for (const TableChannel& c : t.channels) out.channel_names.push_back(c.name);
  std::vector<std::size_t> index(t.axes.size());
  for (std::size_t p = 0; p < t.point_count(); ++p) {
    std::size_t flat = p;
    CsvRows::Row row{0, std::vector<double>(t.axes.size()), {}};
    for (std::size_t a = t.axes.size(); a-- > 0;) {
      row.axes[a] = t.axes[a].values[flat % t.axes[a].values.size()];
      flat /= t.axes[a].values.size();
    }
    for (std::size_t c = 0; c < t.channels.size(); ++c) row.channels.push_back(t.at(p, c));
    out.rows.push_back(std::move(row));
  }
  return out;
}

std::string where(const CsvRows& r, std::size_t line) {
  return line > 0 ? r.source + ":" + std::to_string(line) : r.source;
}

// Places the rows of one or more files on the grid of their distinct axis values. A point given
// twice is an error, unless `allow_equal_repeats` and the values agree (shards that overlap).
Table grid_from_rows(const std::vector<CsvRows>& parts, bool allow_equal_repeats) {
  const CsvRows& first = parts.front();
  Table t;
  t.metadata = first.metadata;
  for (const CsvRows& p : parts) {
    if (p.axis_names != first.axis_names || p.channel_names != first.channel_names)
      fail(p.source, p.header_line, "its columns differ from those of " + first.source);
  }
  for (std::size_t a = 0; a < first.axis_names.size(); ++a) {
    TableAxis axis{first.axis_names[a], unit_of_column(first.axis_names[a]), {}};
    for (const CsvRows& p : parts)
      for (const auto& r : p.rows) axis.values.push_back(r.axes[a]);
    std::sort(axis.values.begin(), axis.values.end());
    axis.values.erase(std::unique(axis.values.begin(), axis.values.end()), axis.values.end());
    t.axes.push_back(std::move(axis));
  }
  for (const std::string& c : first.channel_names) t.channels.push_back({c, unit_of_column(c)});
  const std::size_t points = t.point_count();
  t.values.assign(points * t.channels.size(), 0.0);
  struct Origin {
    const CsvRows* part = nullptr;
    std::size_t line = 0;
  };
  std::vector<Origin> origin(points);
  std::vector<std::size_t> index(t.axes.size());
  for (const CsvRows& p : parts) {
    for (const auto& r : p.rows) {
      for (std::size_t a = 0; a < t.axes.size(); ++a) {
        const auto& v = t.axes[a].values;
        index[a] = static_cast<std::size_t>(std::lower_bound(v.begin(), v.end(), r.axes[a]) - v.begin());
      }
      const std::size_t flat = t.flat_index(index);
      if (origin[flat].part != nullptr) {
        bool same = allow_equal_repeats;
        for (std::size_t c = 0; same && c < r.channels.size(); ++c) same = t.at(flat, c) == r.channels[c];
        if (!same)
          fail(p.source, r.line, (allow_equal_repeats ? "conflicting row: " : "duplicate row: ") +
                                     describe_point(t, index) + " is also on " +
                                     (origin[flat].part == &p ? "line " + std::to_string(origin[flat].line)
                                                              : where(*origin[flat].part, origin[flat].line)) +
                                     (allow_equal_repeats ? " with other values" : ""));
      }
      origin[flat] = {&p, r.line};
      for (std::size_t c = 0; c < r.channels.size(); ++c) t.at(flat, c) = r.channels[c];
    }
  }
  const auto hole = std::find_if(origin.begin(), origin.end(), [](const Origin& o) { return o.part == nullptr; });
  if (hole != origin.end()) {
    std::size_t flat = static_cast<std::size_t>(hole - origin.begin());
    for (std::size_t a = t.axes.size(); a-- > 0;) {
      index[a] = flat % t.axes[a].values.size();
      flat /= t.axes[a].values.size();
    }
    std::size_t rows = 0;
    for (const CsvRows& p : parts) rows += p.rows.size();
    const bool partial = !first.metadata.empty() &&
                         std::any_of(first.metadata.begin(), first.metadata.end(), [](const auto& kv) { return kv.first == "partial"; });
    fail(parts.size() == 1 ? first.source : std::string("merge"), 0,
         "not a full grid: " + std::to_string(rows) + " rows for " + std::to_string(points) + " grid points; missing " +
             describe_point(t, index) +
             (partial ? " (a partial table, e.g. a shard of a sweep: join the parts with `auger table merge`)" : ""));
  }
  return t;
}

}  // namespace

Table parse_table_csv(std::string_view text, const std::string& source) {
  Table t = grid_from_rows({parse_table_rows(text, source)}, false);
  validate_table(t, source);
  check_table_values(t, source);
  return t;
}

Table merge_table_files(const std::vector<std::string>& paths) {
  if (paths.empty()) throw TableError("merge: no tables given");
  std::vector<CsvRows> parts;
  for (const std::string& path : paths) {
    const std::vector<std::uint8_t> bytes = read_file_bytes(path);
    const bool binary = bytes.size() >= 6 && std::memcmp(bytes.data(), kAugtabMagic, 6) == 0;
    if (binary) parts.push_back(rows_of_table(load_table(path), path));
    else parts.push_back(parse_table_rows(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), path));
  }
  Table t = grid_from_rows(parts, true);
  t.metadata.erase(std::remove_if(t.metadata.begin(), t.metadata.end(), [](const auto& kv) { return kv.first == "partial"; }),
                   t.metadata.end());
  t.set_meta("merged_from", std::to_string(paths.size()) + " tables");
  validate_table(t, "merged table");
  return t;
}

std::string format_table_csv(const Table& t) {
  std::ostringstream out;
  for (const auto& kv : t.metadata) out << "# " << kv.first << ": " << kv.second << "\n";
  // The axes are implied when they are exactly the columns before Q_tph; otherwise say so.
  if (t.channels.empty() || t.channels.front().name != "Q_tph") {
    out << "# axes: ";
    for (std::size_t a = 0; a < t.axes.size(); ++a) out << (a ? "," : "") << t.axes[a].name;
    out << "\n";
  }
  for (std::size_t a = 0; a < t.axes.size(); ++a) out << (a ? "," : "") << t.axes[a].name;
  for (const TableChannel& c : t.channels) out << "," << c.name;
  out << "\n";
  std::vector<std::size_t> index(t.axes.size(), 0);
  const std::size_t points = t.point_count();
  for (std::size_t p = 0; p < points; ++p) {
    std::size_t flat = p;
    for (std::size_t a = t.axes.size(); a-- > 0;) {
      index[a] = flat % t.axes[a].values.size();
      flat /= t.axes[a].values.size();
    }
    for (std::size_t a = 0; a < t.axes.size(); ++a)
      out << (a ? "," : "") << format_number(t.axes[a].values[index[a]]);
    for (std::size_t c = 0; c < t.channels.size(); ++c) out << "," << format_number(t.at(p, c));
    out << "\n";
  }
  return out.str();
}

std::vector<std::uint8_t> encode_augtab(const Table& t) {
  validate_table(t, "table");
  std::string meta;
  for (const auto& kv : t.metadata) {
    if (kv.first.find_first_of(":\n") != std::string::npos || kv.second.find('\n') != std::string::npos)
      throw TableError("metadata key '" + kv.first + "' or its value holds a newline or colon");
    meta += kv.first + ": " + kv.second + "\n";
  }
  while (meta.size() % 8 != 0) meta.push_back('\0');
  const std::size_t header = kAugtabHeaderBytes + t.axes.size() * kAugtabAxisBytes +
                             t.channels.size() * kAugtabChannelBytes + meta.size();
  std::size_t axis_points = 0;
  for (const TableAxis& a : t.axes) axis_points += a.values.size();
  const std::size_t total = header + 8 * (axis_points + t.values.size());
  if (total > 0xFFFFFFFFu) throw TableError("table too large for .augtab (over 4 GiB)");

  std::vector<std::uint8_t> b(total, 0);
  std::memcpy(b.data(), kAugtabMagic, sizeof kAugtabMagic);
  put_u32(b, 8, kAugtabVersion);
  put_u32(b, 12, static_cast<std::uint32_t>(header));
  put_u32(b, 16, static_cast<std::uint32_t>(t.axes.size()));
  put_u32(b, 20, static_cast<std::uint32_t>(t.channels.size()));
  put_u32(b, 24, static_cast<std::uint32_t>(meta.size()));
  put_u32(b, 28, static_cast<std::uint32_t>(total));
  put_u64(b, 32, t.values.size());
  std::size_t at = kAugtabHeaderBytes;
  for (const TableAxis& a : t.axes) {
    if (a.unit.size() >= kUnitBytes) throw TableError("unit '" + a.unit + "' too long");
    put_text(b, at, a.name);
    put_text(b, at + kNameBytes, a.unit);
    put_u32(b, at + kNameBytes + kUnitBytes, static_cast<std::uint32_t>(a.values.size()));
    at += kAugtabAxisBytes;
  }
  for (const TableChannel& c : t.channels) {
    if (c.unit.size() >= kUnitBytes) throw TableError("unit '" + c.unit + "' too long");
    put_text(b, at, c.name);
    put_text(b, at + kNameBytes, c.unit);
    at += kAugtabChannelBytes;
  }
  put_text(b, at, meta);
  at += meta.size();
  for (const TableAxis& a : t.axes) {
    std::memcpy(b.data() + at, a.values.data(), 8 * a.values.size());
    at += 8 * a.values.size();
  }
  std::memcpy(b.data() + at, t.values.data(), 8 * t.values.size());
  const std::uint32_t crc = crc32_update(0, b.data(), b.size());  // CRC field is still zero
  put_u32(b, 40, crc);
  return b;
}

Table table_from_view(const TableView& v) {
  Table t;
  for (std::size_t a = 0; a < v.axis_count(); ++a) {
    TableAxis axis{v.axis_name(a), v.axis_unit(a), {}};
    for (std::size_t i = 0; i < v.axis_size(a); ++i) axis.values.push_back(v.axis_value(a, i));
    t.axes.push_back(std::move(axis));
  }
  for (std::size_t c = 0; c < v.channel_count(); ++c) t.channels.push_back({v.channel_name(c), v.channel_unit(c)});
  t.values.resize(v.point_count() * v.channel_count());
  for (std::size_t p = 0; p < v.point_count(); ++p)
    for (std::size_t c = 0; c < v.channel_count(); ++c) t.at(p, c) = v.value(p, c);
  const std::string_view meta(v.metadata(), v.metadata_size());
  for (std::size_t pos = 0; pos < meta.size();) {
    std::size_t end = meta.find('\n', pos);
    if (end == std::string_view::npos) end = meta.size();
    const std::string_view line = meta.substr(pos, end - pos);
    const std::size_t colon = line.find(':');
    if (colon != std::string_view::npos)
      t.metadata.emplace_back(std::string(trim(line.substr(0, colon))), std::string(trim(line.substr(colon + 1))));
    pos = end + 1;
  }
  return t;
}

Table parse_augtab(const std::uint8_t* data, std::size_t size, const std::string& source) {
  TableView view;
  const Status s = view.open(data, size);
  if (s != Status::kOk) throw TableError(source + ": " + status_message(s));
  Table t = table_from_view(view);
  validate_table(t, source);
  check_table_values(t, source);
  return t;
}

std::vector<std::uint8_t> read_file_bytes(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw TableError(path + ": is a folder, not a table file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw TableError(path + ": cannot open: " + std::strerror(errno));
  std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw TableError(path + ": read error");
  return bytes;
}

Table load_table(const std::string& path) {
  const std::vector<std::uint8_t> bytes = read_file_bytes(path);
  const bool binary_name = path.size() >= 7 && path.compare(path.size() - 7, 7, ".augtab") == 0;
  const bool binary_magic = bytes.size() >= 6 && std::memcmp(bytes.data(), kAugtabMagic, 6) == 0;
  if (binary_name || binary_magic) return parse_augtab(bytes.data(), bytes.size(), path);
  if (std::find(bytes.begin(), bytes.end(), 0) != bytes.end())
    throw TableError(path + ": neither an .augtab table (wrong magic) nor CSV text");
  return parse_table_csv(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), path);
}

void save_table(const Table& table, const std::string& path) {
  const bool csv = path.size() >= 4 && path.compare(path.size() - 4, 4, ".csv") == 0;
  std::string data;
  if (csv) {
    validate_table(table, path);
    data = format_table_csv(table);
  } else {
    const auto bytes = encode_augtab(table);
    data.assign(bytes.begin(), bytes.end());
  }
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw TableError(tmp + ": cannot write: " + std::strerror(errno));
    out.write(data.data(), static_cast<std::streamsize>(data.size()));
    out.flush();
    if (!out) {
      std::remove(tmp.c_str());
      throw TableError(tmp + ": write failed (disk full?)");
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string err = std::strerror(errno);
    std::remove(tmp.c_str());
    throw TableError(path + ": cannot replace: " + err);
  }
}

std::string describe_table(const Table& t) {
  std::ostringstream out;
  out << "grid: " << t.point_count() << " points x " << t.channels.size() << " channels\n";
  out << "axes:\n";
  for (const TableAxis& a : t.axes) {
    out << "  " << a.name << " [" << (a.unit.empty() ? "-" : a.unit) << "]: " << a.values.size()
        << (a.values.size() == 1 ? " value " : " values ") << format_number(a.values.front());
    if (a.values.size() > 1) out << " .. " << format_number(a.values.back());
    out << "\n";
  }
  out << "channels:\n";
  for (std::size_t c = 0; c < t.channels.size(); ++c) {
    double lo = t.at(0, c), hi = lo;
    for (std::size_t p = 0; p < t.point_count(); ++p) {
      lo = std::min(lo, t.at(p, c));
      hi = std::max(hi, t.at(p, c));
    }
    out << "  " << t.channels[c].name << " [" << (t.channels[c].unit.empty() ? "-" : t.channels[c].unit)
        << "]: " << format_number(lo) << " .. " << format_number(hi) << "\n";
  }
  if (!t.metadata.empty()) {
    out << "metadata:\n";
    for (const auto& kv : t.metadata) out << "  " << kv.first << ": " << kv.second << "\n";
  }
  return out.str();
}

std::string format_c_header(const std::vector<std::uint8_t>& blob, const std::string& symbol,
                            const std::string& source_name) {
  if (symbol.empty() || !(std::isalpha(static_cast<unsigned char>(symbol[0])) || symbol[0] == '_') ||
      !std::all_of(symbol.begin(), symbol.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }))
    throw TableError("'" + symbol + "' is not a C identifier");
  std::string guard = symbol;
  std::transform(guard.begin(), guard.end(), guard.begin(), [](char c) { return static_cast<char>(std::toupper(static_cast<unsigned char>(c))); });
  std::ostringstream out;
  out << "/* Generated by `auger table header` from " << source_name << ": do not edit.\n"
      << " * An .augtab table, loaded in place by auger_init(); " << blob.size() << " bytes. */\n"
      << "#ifndef " << guard << "_H\n#define " << guard << "_H\n\n"
      << "#include <stddef.h>\n#include <stdint.h>\n\n"
      << "static const uint8_t " << symbol << "[" << blob.size() << "] = {";
  static const char kHex[] = "0123456789abcdef";
  for (std::size_t i = 0; i < blob.size(); ++i) {
    out << (i % 12 == 0 ? "\n    " : " ") << "0x" << kHex[blob[i] >> 4] << kHex[blob[i] & 15]
        << (i + 1 < blob.size() ? "," : "");
  }
  out << "\n};\nstatic const size_t " << symbol << "_len = " << blob.size() << "u;\n\n#endif\n";
  return out.str();
}

bool parse_table_length_m(const char* text, std::size_t length, double* length_m) {
  if (length == 0 || length > 60) return false;
  char buf[64];
  std::memcpy(buf, text, length);
  buf[length] = '\0';
  char* end = nullptr;
  const double v = std::strtod(buf, &end);
  if (end != buf + length || !(v >= kMinTableLength_m && v <= kMaxTableLength_m)) return false;
  *length_m = v;
  return true;
}

bool table_length_m(const TableView& table, double* length_m) {
  const char* value = nullptr;
  std::size_t len = 0;
  return table.metadata_value("L_m", &value, &len) && parse_table_length_m(value, len, length_m);
}

}  // namespace auger
