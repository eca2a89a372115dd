// The table of log file formats (log_formats.hpp) and the readers of the two formats that live
// elsewhere (candump.cpp, store.cpp) behind the FrameReader interface. The only place that picks
// a reader for a file.
#include "auger/logger/can/log_formats.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "auger/logger/can/asc.hpp"
#include "auger/logger/can/blf.hpp"
#include "auger/logger/store/store.hpp"

namespace auger::logger {

namespace {

class CandumpReader : public FrameReader {
 public:
  explicit CandumpReader(const std::string& path) : file_(path) {}
  bool next(CanFrame* out) override { return file_.next(out); }
  SourceStats stats() const override {
    const CandumpStats& cs = file_.parser().stats();
    SourceStats st;
    st.frames = cs.frames;
    st.bad_lines = cs.bad_lines;
    st.duplicates = cs.duplicates;
    st.backward = cs.backward;
    st.issues = cs.issues;
    return st;
  }

 private:
  CandumpFile file_;
};

class SqliteReader : public FrameReader {
 public:
  explicit SqliteReader(const std::string& path) : reader_(path) {}
  bool next(CanFrame* out) override {
    if (!reader_.next(out)) return false;
    ++frames_;
    return true;
  }
  SourceStats stats() const override {
    SourceStats st;
    st.frames = frames_;
    st.bad_rows = reader_.bad_rows();
    return st;
  }

 private:
  MessagesReader reader_;
  std::size_t frames_ = 0;
};

bool sniff_sqlite(std::string_view head, const std::string&) {
  return head.size() >= 16 && std::memcmp(head.data(), "SQLite format 3", 16) == 0;
}
bool sniff_candump(std::string_view, const std::string&) { return true; }
std::unique_ptr<FrameReader> open_sqlite(const std::string& path) { return std::make_unique<SqliteReader>(path); }
std::unique_ptr<FrameReader> open_candump(const std::string& path) { return std::make_unique<CandumpReader>(path); }

}  // namespace

const std::vector<LogFormat>& log_formats() {
  // Tried in order: the formats with a signature first, candump (any text) last.
  static const std::vector<LogFormat> kFormats = {
      {"sqlite", "python-can SQLite .db", sniff_sqlite, open_sqlite},
      {"blf", "Vector BLF", sniff_blf, open_blf},
      {"asc", "Vector ASC", sniff_asc, open_asc},
      {"candump", "candump -l log", sniff_candump, open_candump},
  };
  return kFormats;
}

const LogFormat& detect_log_format(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) throw std::runtime_error(path + ": cannot open log: " + std::strerror(errno));
  char head[kSniffBytes];
  const std::size_t n = std::fread(head, 1, sizeof head, f);
  std::fclose(f);
  const std::string_view view(head, n);
  for (const LogFormat& format : log_formats())
    if (format.sniff(view, path)) return format;
  return log_formats().back();
}

std::unique_ptr<FrameReader> open_log(const std::string& path) { return detect_log_format(path).open(path); }

std::string issue_place(const SourceStats& stats, const LineIssue& issue) {
  return (stats.byte_offsets ? "byte " : "line ") + std::to_string(issue.line);
}

std::string log_format_list() {
  std::string text;
  const auto& formats = log_formats();
  for (auto it = formats.rbegin(); it != formats.rend(); ++it) {
    if (!text.empty()) text += ", ";
    text += it->description;
  }
  return text;
}

}  // namespace auger::logger
