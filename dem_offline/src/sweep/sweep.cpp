// Sweeps (sweep.hpp): the sweep file and grid read, every case run by a case runner and journaled
// (a sweep resumes), shards of the grid, the table written, and the same loop over MPI ranks.
#include "auger/dem/sweep/sweep.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <ostream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <toml++/toml.h>

#include "auger/dem/errors.hpp"
#include "auger/estimator/table.hpp"
#include "auger/estimator/table_view.hpp"

#ifdef AUGER_HAVE_MPI
#include <mpi.h>
#endif

namespace auger::dem {
namespace {

std::string at_line(const std::string& file, const toml::node& n) {
  return file + ":" + std::to_string(n.source().begin.line);
}

// "start:stop:step", stop included when the steps land on it.
std::vector<double> parse_grid_range(const std::string& text, const std::string& where) {
  double a = 0, b = 0, step = 0;
  char extra = 0;
  if (std::sscanf(text.c_str(), "%lf:%lf:%lf%c", &a, &b, &step, &extra) != 3 || !(step > 0) || b < a)
    throw BadInput<std::runtime_error>(where + ": '" + text + "' is not a range start:stop:step with stop >= start and step > 0");
  std::vector<double> v;
  for (long k = 0;; ++k) {
    const double x = a + static_cast<double>(k) * step;
    if (x > b + 1e-9 * std::max(1.0, std::abs(b))) break;
    if (k >= 100000) throw OverLimit<std::runtime_error>(where + ": '" + text + "' makes more than 100000 values");
    v.push_back(std::abs(x - b) < 1e-9 * std::max(1.0, std::abs(b)) ? b : x);
  }
  return v;
}

std::vector<double> read_axis(const toml::table& grid, const std::string& file, const char* key, bool required) {
  const toml::node* n = grid.get(key);
  if (n == nullptr) {
    if (required) throw BadInput<std::runtime_error>(file + ": [grid] needs " + key + " (an array of numbers)");
    return {};
  }
  std::vector<double> v;
  if (n->is_string()) {
    v = parse_grid_range(*n->value<std::string>(), at_line(file, *n) + ": [grid] " + key);
  } else {
    const toml::array* arr = n->as_array();
    if (arr == nullptr || arr->empty())
      throw BadInput<std::runtime_error>(at_line(file, *n) + ": [grid] " + key +
                                         " must be a non-empty array of numbers or a range \"start:stop:step\"");
    for (const toml::node& item : *arr) {
      if (!item.is_number())
        throw BadInput<std::runtime_error>(at_line(file, item) + ": [grid] " + key + " holds a value that is not a number");
      v.push_back(*item.value<double>());
    }
  }
  for (double x : v)
    if (!std::isfinite(x) || x < 0)
      throw BadInput<std::runtime_error>(at_line(file, *n) + ": [grid] " + key + " values must be finite and >= 0");
  std::vector<double> sorted = v;
  std::sort(sorted.begin(), sorted.end());
  if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
    throw BadInput<std::runtime_error>(at_line(file, *n) + ": [grid] " + key + " lists a value twice");
  return sorted;
}

void check_keys(const toml::table& t, const std::string& file, const char* section, const std::set<std::string>& known) {
  for (const auto& [k, v] : t)
    if (!known.count(std::string(k.str())))
      throw BadInput<std::runtime_error>(at_line(file, v) + ": unknown key '" + std::string(k.str()) + "' in [" + section + "]");
}

// Columns of the journal and the table.
std::vector<std::string> axis_columns(const SweepSpec& spec) {
  std::vector<std::string> c = {"D_mm", "d_mm", "s_mm", "n_rpm"};
  if (!spec.fill_set.empty()) c.push_back("fill_set");
  return c;
}

const std::vector<std::string> kChannels = {"Q_tph",    "P_kW",    "fill",  "Q_std_tph",   "P_std_kW",
                                            "fill_std", "run_s",   "steps", "eta_v",       "eta_v_std",
                                            "E_kWh_per_t", "E_std_kWh_per_t"};

std::vector<double> coordinates(const SweepSpec& spec, const SweepCase& c) {
  std::vector<double> v = {c.D_mm, c.d_mm, c.s_mm, c.n_rpm};
  if (!spec.fill_set.empty()) v.push_back(c.fill_set);
  return v;
}

// A result as the values of kChannels, and back: the journal, the table and MPI's messages.
std::vector<double> channels_of(const CaseResult& r) {
  return {r.Q_tph, r.P_kW,  r.fill,  r.Q_std_tph, r.P_std_kW,     r.fill_std,
          r.run_s, r.steps, r.eta_v, r.eta_v_std, r.E_kWh_per_t, r.E_std_kWh_per_t};
}

CaseResult result_of(const double* v) {
  CaseResult r;
  r.Q_tph = v[0], r.P_kW = v[1], r.fill = v[2], r.Q_std_tph = v[3], r.P_std_kW = v[4], r.fill_std = v[5];
  r.run_s = v[6], r.steps = v[7], r.eta_v = v[8], r.eta_v_std = v[9], r.E_kWh_per_t = v[10];
  r.E_std_kWh_per_t = v[11];
  return r;
}

std::string crc_text(std::uint32_t crc) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%08x", crc);
  return buf;
}

std::string describe(const SweepSpec& spec, const SweepCase& c) {
  std::ostringstream s;
  s << "D " << c.D_mm << " d " << c.d_mm << " s " << c.s_mm << " mm, n " << c.n_rpm << " rpm";
  if (!spec.fill_set.empty()) s << ", fill " << c.fill_set;
  return s.str();
}

std::string replace_extension(const std::string& path, const std::string& ext) {
  const std::size_t slash = path.find_last_of('/');
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return path + ext;
  return path.substr(0, dot) + ext;
}

}  // namespace

SweepSpec load_sweep(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoFailure(path + ": cannot open the sweep file");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  toml::table root;
  try {
    root = toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << path << ":" << e.source().begin.line << ": " << e.description();
    throw BadInput<std::runtime_error>(os.str());
  }
  check_keys(root, path, "top level", {"sweep", "grid", "case"});
  SweepSpec spec;
  spec.source = path;
  spec.crc = crc32_update(0, reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
  const toml::table* sweep = root["sweep"].as_table();
  const toml::table* grid = root["grid"].as_table();
  const toml::table* kase = root["case"].as_table();
  if (sweep == nullptr) throw BadInput<std::runtime_error>(path + ": missing [sweep] (name, L_m)");
  if (grid == nullptr) throw BadInput<std::runtime_error>(path + ": missing [grid] (D_mm, d_mm, s_mm, n_rpm)");
  if (kase == nullptr) throw BadInput<std::runtime_error>(path + ": missing [case] (kind, and what the case runs)");
  check_keys(*sweep, path, "sweep", {"name", "L_m", "provenance"});
  check_keys(*grid, path, "grid", {"D_mm", "d_mm", "s_mm", "n_rpm", "fill_set"});
  spec.name = sweep->get("name") && sweep->get("name")->is_string() ? *sweep->get("name")->value<std::string>() : "";
  if (spec.name.empty()) throw BadInput<std::runtime_error>(path + ": [sweep] name must be a non-empty string");
  if (const toml::node* p = sweep->get("provenance")) {
    if (!p->is_string() || p->value<std::string>()->find('\n') != std::string::npos)
      throw BadInput<std::runtime_error>(at_line(path, *p) + ": [sweep] provenance must be a string of one line");
    spec.provenance = *p->value<std::string>();
  }
  if (const toml::node* L = sweep->get("L_m")) {
    if (!L->is_number() || !(*L->value<double>() > 0))
      throw BadInput<std::runtime_error>(at_line(path, *L) + ": [sweep] L_m must be a positive number (m)");
    spec.length_m = *L->value<double>();
  }
  spec.D_mm = read_axis(*grid, path, "D_mm", true);
  spec.d_mm = read_axis(*grid, path, "d_mm", true);
  spec.s_mm = read_axis(*grid, path, "s_mm", true);
  spec.n_rpm = read_axis(*grid, path, "n_rpm", true);
  spec.fill_set = read_axis(*grid, path, "fill_set", false);
  for (double D : spec.D_mm)
    for (double d : spec.d_mm)
      if (!(d < D)) throw BadInput<std::runtime_error>(path + ": [grid] shaft diameter " + format_number(d) +
                                                       " mm is not below outer diameter " + format_number(D) + " mm");
  const toml::node* kind = kase->get("kind");
  if (kind == nullptr || !kind->is_string())
    throw BadInput<std::runtime_error>(path + ": [case] kind must be a string");
  spec.case_kind = *kind->value<std::string>();
  std::ostringstream case_text;
  case_text << *kase;
  spec.case_toml = case_text.str();
  return spec;
}

std::vector<SweepCase> sweep_cases(const SweepSpec& spec) {
  std::vector<SweepCase> cases;
  const std::vector<double> fills = spec.fill_set.empty() ? std::vector<double>{0.0} : spec.fill_set;
  for (double D : spec.D_mm)
    for (double d : spec.d_mm)
      for (double s : spec.s_mm)
        for (double n : spec.n_rpm)
          for (double f : fills) cases.push_back({cases.size(), D, d, s, n, f});
  return cases;
}

Shard parse_shard(const std::string& text) {
  const std::size_t slash = text.find('/');
  Shard shard;
  try {
    if (slash == std::string::npos) throw std::invalid_argument("");
    std::size_t used = 0;
    shard.index = std::stoul(text.substr(0, slash), &used);
    if (used != slash) throw std::invalid_argument("");
    shard.count = std::stoul(text.substr(slash + 1), &used);
    if (used != text.size() - slash - 1) throw std::invalid_argument("");
  } catch (const std::exception&) {
    throw BadInput<std::invalid_argument>("--shard: '" + text + "' is not i/N (for example 0/4)");
  }
  if (shard.count == 0 || shard.index >= shard.count)
    throw BadInput<std::invalid_argument>("--shard: '" + text + "' needs 0 <= i < N");
  return shard;
}

std::string journal_path(const SweepOptions& options) {
  if (options.shard.count > 1) return options.output;
  return replace_extension(options.output, ".partial.csv");
}

namespace {

// The finished cases of a journal, by case index.
std::map<std::size_t, CaseResult> read_journal(const SweepSpec& spec, const std::string& path) {
  std::map<std::size_t, CaseResult> done;
  std::ifstream in(path, std::ios::binary);
  if (!in) return done;
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // No finished case (empty, or its header only: the first case stopped): start it afresh.
  std::size_t data_lines = 0;  // the header and the rows
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first != std::string::npos && line[first] != '#') ++data_lines;
  }
  if (data_lines <= 1) {
    in.close();
    std::remove(path.c_str());
    return done;
  }
  const TableRows rows = parse_table_rows(text, path);
  std::string crc;
  for (const auto& kv : rows.metadata)
    if (kv.first == "sweep_crc") crc = kv.second;
  if (crc != crc_text(spec.crc))
    throw BadInput<std::runtime_error>(path + ": this journal was made from another sweep file (sweep_crc " + crc + ", " +
                                       spec.source + " has " + crc_text(spec.crc) +
                                       "); move it away to start the sweep over");
  if (rows.axis_names != axis_columns(spec) || rows.channel_names != kChannels) {
    std::string have;
    for (const std::string& c : rows.channel_names) have += (have.empty() ? "" : ",") + c;
    throw BadInput<std::runtime_error>(path + ": its columns are not those of this sweep (channels " + have +
                                       "; an older auger-dem wrote it: finish it with that version, or move it away to "
                                       "start the sweep over)");
  }
  const std::vector<SweepCase> cases = sweep_cases(spec);
  std::map<std::vector<double>, std::size_t> index_of;
  for (const SweepCase& c : cases) index_of[coordinates(spec, c)] = c.index;
  for (const auto& r : rows.rows) {
    const auto it = index_of.find(r.axes);
    if (it == index_of.end())
      throw BadInput<std::runtime_error>(path + ":" + std::to_string(r.line) + ": a case that is not on the sweep's grid");
    const auto& v = r.channels;
    done[it->second] = result_of(v.data());
  }
  return done;
}

class JournalWriter {
 public:
  JournalWriter(const SweepSpec& spec, const SweepOptions& options, bool fresh)
      : spec_(spec), path_(journal_path(options)) {
    file_ = std::fopen(path_.c_str(), "ab");
    if (file_ == nullptr) throw IoFailure(path_ + ": cannot open the sweep journal for writing");
    if (fresh) {
      std::string head = "# partial: sweep " + spec.name;
      if (options.shard.count > 1)
        head += ", shard " + std::to_string(options.shard.index) + "/" + std::to_string(options.shard.count);
      head += "\n# sweep_crc: " + crc_text(spec.crc) + "\n";
      head += provenance(spec, options);
      std::string columns;
      for (const std::string& c : axis_columns(spec)) columns += (columns.empty() ? "" : ",") + c;
      for (const std::string& c : kChannels) columns += "," + c;
      write(head + columns + "\n");
    }
  }
  ~JournalWriter() {
    if (file_ != nullptr) std::fclose(file_);
  }
  JournalWriter(const JournalWriter&) = delete;
  JournalWriter& operator=(const JournalWriter&) = delete;

  void record(const SweepCase& c, const CaseResult& r) {
    std::string line;
    for (double v : coordinates(spec_, c)) line += (line.empty() ? "" : ",") + format_number(v);
    for (double v : channels_of(r)) line += "," + format_number(v);
    write(line + "\n");
  }

  static std::string provenance(const SweepSpec& spec, const SweepOptions& options) {
    std::string p = "# L_m: " + format_number(spec.length_m) + "\n";
    p += "# source: auger-dem sweep " + spec.name + "\n";
    p += "# scenario: " + spec.source.substr(spec.source.find_last_of('/') + 1) + " (crc32 " + crc_text(spec.crc) +
         ", case kind " + spec.case_kind + ")\n";
    if (!spec.provenance.empty()) p += "# provenance: " + spec.provenance + "\n";
    if (!options.engine_version.empty()) p += "# engine_version: " + options.engine_version + "\n";
    if (!options.created.empty()) p += "# created: " + options.created + "\n";
    if (options.bulk_density_kg_m3 > 0)
      p += "# bulk_density_kg_m3: " + format_number(options.bulk_density_kg_m3) +
           "\n# eta_v: Q / (bulk_density_kg_m3 pi/4 (D^2 - d^2) s n)\n";
    p += "# run_length: per case in the channels run_s (simulated s) and steps\n";
    return p;
  }

 private:
  // Each finished case reaches the disk before the next starts: a stopped sweep loses at most
  // the case it was running.
  void write(const std::string& text) {
    if (std::fwrite(text.data(), 1, text.size(), file_) != text.size() || std::fflush(file_) != 0 ||
        ::fsync(::fileno(file_)) != 0)
      throw IoFailure(path_ + ": cannot write the sweep journal (disk full?)");
  }

  const SweepSpec& spec_;
  std::string path_;
  std::FILE* file_ = nullptr;
};

void write_table(const SweepSpec& spec, const SweepOptions& options, const std::map<std::size_t, CaseResult>& done) {
  Table t;
  for (const std::string& c : axis_columns(spec)) t.axes.push_back({c, unit_of_column(c), {}});
  t.axes[0].values = spec.D_mm;
  t.axes[1].values = spec.d_mm;
  t.axes[2].values = spec.s_mm;
  t.axes[3].values = spec.n_rpm;
  if (!spec.fill_set.empty()) t.axes[4].values = spec.fill_set;
  for (const std::string& c : kChannels) t.channels.push_back({c, unit_of_column(c)});
  for (const auto& kv : done)
    for (double v : channels_of(kv.second)) t.values.push_back(v);
  std::istringstream meta(JournalWriter::provenance(spec, options));
  for (std::string line; std::getline(meta, line);) {
    const std::size_t colon = line.find(':');
    t.metadata.emplace_back(line.substr(2, colon - 2), line.substr(colon + 2));
  }
  save_table(t, options.output);
  save_table(t, replace_extension(options.output, ".csv"));
}

// Shared by the serial and the MPI sweep: what is left to run, and the bookkeeping after.
struct SweepState {
  std::vector<SweepCase> mine;  // this shard's cases still to run
  std::map<std::size_t, CaseResult> done;
  std::size_t shard_cases = 0;
  bool fresh = true;
};

SweepState prepare_sweep(const SweepSpec& spec, const SweepOptions& options) {
  if (options.output.empty()) throw BadInput<std::runtime_error>("sweep: no output table given (-o)");
  if (options.shard.count > 1 && (options.output.size() < 4 || options.output.compare(options.output.size() - 4, 4, ".csv") != 0))
    throw BadInput<std::runtime_error>("--shard writes a partial table, which is CSV: give -o NAME.shard" +
                                       std::to_string(options.shard.index) + ".csv");
  SweepState st;
  st.done = read_journal(spec, journal_path(options));
  st.fresh = st.done.empty() && !std::ifstream(journal_path(options)).good();
  for (const SweepCase& c : sweep_cases(spec)) {
    if (c.index % options.shard.count != options.shard.index) continue;
    ++st.shard_cases;
    if (!st.done.count(c.index)) st.mine.push_back(c);
  }
  return st;
}

void finish_sweep(const SweepSpec& spec, const SweepOptions& options, const SweepState& st, SweepReport* report,
                  std::ostream& progress) {
  report->cases = st.shard_cases;
  report->journal = journal_path(options);
  const bool complete = options.shard.count == 1 && st.done.size() == sweep_cases(spec).size();
  if (complete) {
    write_table(spec, options, st.done);  // the journal stays: running again only rewrites the table
    report->table_written = true;
    progress << "sweep " << spec.name << ": wrote " << options.output << " and its CSV ("
             << st.done.size() << " cases)\n";
  } else {
    progress << "sweep " << spec.name << ": " << report->journal << " holds this shard's "
             << st.shard_cases << " cases; join the shards with `auger table merge`\n";
  }
}

void report_case(const CaseResult& r, double elapsed_s, std::size_t finished, std::size_t total, std::ostream& progress) {
  const double eta = elapsed_s / static_cast<double>(finished) * static_cast<double>(total - finished);
  progress << "  Q " << r.Q_tph << " +- " << r.Q_std_tph << " t/h, P " << r.P_kW << " +- " << r.P_std_kW
           << " kW after " << r.run_s << " s simulated; elapsed " << static_cast<long>(elapsed_s) << " s, ETA "
           << static_cast<long>(eta) << " s\n" << std::flush;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

SweepReport run_sweep(const SweepSpec& spec, const CaseRunner& runner, const SweepOptions& options,
                      std::ostream& progress) {
  SweepState st = prepare_sweep(spec, options);
  SweepReport report;
  report.resumed = st.shard_cases - st.mine.size();
  if (report.resumed > 0) progress << "sweep " << spec.name << ": " << report.resumed << " cases already done, not run again\n";
  {
    JournalWriter journal(spec, options, st.fresh);
    const auto start = std::chrono::steady_clock::now();
    for (std::size_t k = 0; k < st.mine.size(); ++k) {
      const SweepCase& c = st.mine[k];
      progress << "case " << k + 1 << "/" << st.mine.size() << ": " << describe(spec, c) << "\n" << std::flush;
      const CaseResult r = runner(spec, c, progress);
      journal.record(c, r);
      st.done[c.index] = r;
      ++report.run;
      report_case(r, seconds_since(start), k + 1, st.mine.size(), progress);
    }
  }
  finish_sweep(spec, options, st, &report, progress);
  return report;
}

#ifdef AUGER_HAVE_MPI

bool sweep_has_mpi() { return true; }

SweepReport run_sweep_mpi(const SweepSpec& spec, const CaseRunner& runner, const SweepOptions& options,
                          std::ostream& progress) {
  constexpr int kResultTag = 7;
  constexpr int kValues = 13;  // case index, then the channels of CaseResult
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);

  // Rank 0 reads the journal and deals out what is left; every rank knows the grid.
  SweepState st;
  std::vector<unsigned long long> pending;
  if (rank == 0) {
    st = prepare_sweep(spec, options);
    for (const SweepCase& c : st.mine) pending.push_back(c.index);
  }
  unsigned long long count = pending.size();
  MPI_Bcast(&count, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD);
  pending.resize(count);
  MPI_Bcast(pending.data(), static_cast<int>(count), MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD);
  const std::vector<SweepCase> cases = sweep_cases(spec);

  SweepReport report;
  std::unique_ptr<JournalWriter> journal;
  if (rank == 0) {
    report.resumed = st.shard_cases - st.mine.size();
    journal = std::make_unique<JournalWriter>(spec, options, st.fresh);
  }
  std::size_t finished = 0;
  const auto start = std::chrono::steady_clock::now();
  auto take = [&](const double* v) {
    const SweepCase& c = cases[static_cast<std::size_t>(v[0])];
    const CaseResult r = result_of(v + 1);
    journal->record(c, r);
    st.done[c.index] = r;
    ++finished;
    progress << "case " << describe(spec, c) << " done (" << finished << "/" << pending.size() << ")\n";
    report_case(r, seconds_since(start), finished, pending.size(), progress);
  };
  auto drain = [&](bool wait) {
    for (;;) {
      int flag = 0;
      MPI_Status status;
      if (wait) {
        MPI_Probe(MPI_ANY_SOURCE, kResultTag, MPI_COMM_WORLD, &status);
        flag = 1;
      } else {
        MPI_Iprobe(MPI_ANY_SOURCE, kResultTag, MPI_COMM_WORLD, &flag, &status);
      }
      if (!flag) return;
      double v[kValues];
      MPI_Recv(v, kValues, MPI_DOUBLE, status.MPI_SOURCE, kResultTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      take(v);
      if (wait) return;
    }
  };

  for (std::size_t k = static_cast<std::size_t>(rank); k < pending.size(); k += static_cast<std::size_t>(size)) {
    const SweepCase& c = cases[pending[k]];
    const CaseResult r = runner(spec, c, progress);
    ++report.run;
    double v[kValues] = {static_cast<double>(c.index)};
    const std::vector<double> values = channels_of(r);
    std::copy(values.begin(), values.end(), v + 1);
    if (rank == 0) {
      take(v);
      drain(false);
    } else {
      MPI_Send(v, kValues, MPI_DOUBLE, 0, kResultTag, MPI_COMM_WORLD);
    }
  }
  if (rank == 0) {
    while (finished < pending.size()) drain(true);
    journal.reset();
    finish_sweep(spec, options, st, &report, progress);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  return report;
}

#else

bool sweep_has_mpi() { return false; }

SweepReport run_sweep_mpi(const SweepSpec&, const CaseRunner&, const SweepOptions&, std::ostream&) {
  throw std::runtime_error("this build has no MPI: install libopenmpi-dev and rebuild, or run the sweep with --shard");
}

#endif

}  // namespace auger::dem
