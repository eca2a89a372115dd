// The plant logger's commands: decode, replay, status, log (live SocketCAN), logger-bench,
// sample-plant. Each parses its options, calls auger::logger and prints.
#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "auger/logger/plant/bench.hpp"
#include "auger/logger/can/can_source.hpp"
#include "auger/logger/can/dbc.hpp"
#include "auger/logger/can/decoder.hpp"
#include "auger/logger/can/log_formats.hpp"
#include "auger/logger/plant/plant.hpp"
#include "auger/logger/plant/replay.hpp"
#include "auger/logger/plant/sample.hpp"
#include "auger/logger/store/store.hpp"
#include "auger/units.hpp"
#include "commands.hpp"
#ifdef AUGER_HAVE_WEB
#include "http_flags.hpp"
#endif

namespace auger::cli {
namespace {

using namespace auger::logger;

// Set by SIGINT/SIGTERM during a replay: the replay commits what it read and prints its summary.
std::atomic<bool> g_stop_replay{false};

extern "C" void on_stop_signal(int) { g_stop_replay.store(true); }

// Catches SIGINT and SIGTERM while it lives, restoring the previous handlers after.
struct StopSignals {
  using Handler = void (*)(int);
  Handler old_int, old_term;
  StopSignals() {
    g_stop_replay.store(false);
    old_int = std::signal(SIGINT, on_stop_signal);
    old_term = std::signal(SIGTERM, on_stop_signal);
  }
  ~StopSignals() {
    std::signal(SIGINT, old_int);
    std::signal(SIGTERM, old_term);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
};

struct StoreFlags {
  double retention_age_h = 0.0;
  double retention_size_MB = 0.0;
  double commit_interval_s = 1.0;

  void add(CLI::App* cmd) {
    cmd->add_option("--retention-age-h", retention_age_h, "keep only this many hours of data (0: all)")
        ->check(CLI::NonNegativeNumber);
    cmd->add_option("--retention-size-MB", retention_size_MB, "keep the data below this size (0: no limit)")
        ->check(CLI::NonNegativeNumber);
    cmd->add_option("--commit-interval-s", commit_interval_s, "most seconds of data at risk (default 1)")
        ->check(CLI::PositiveNumber);
  }
  StoreOptions options() const {
    StoreOptions o;
    o.retention_age_s = retention_age_h * 3600.0;
    o.retention_bytes = static_cast<std::int64_t>(retention_size_MB * 1e6);
    o.commit_interval_s = commit_interval_s;
    return o;
  }
};

void register_decode(CLI::App& app) {
  struct Opts {
    std::string dbc, log;
    bool json = false;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* cmd = app.add_subcommand("decode", "decode the frames of a recorded CAN log with a DBC");
  cmd->add_option("--dbc", o->dbc, "DBC file")->required();
  cmd->add_option("log", o->log, "the log: " + log_format_list())->required();
  cmd->add_flag("--json", o->json, "JSON lines: ts, id, ext, msg, phys (and text for value tables)");
  cmd->callback([o] {
    const DbcDatabase dbc = load_dbc(o->dbc);
    for (const DbcWarning& w : dbc.warnings) std::cerr << o->dbc << ":" << w.line << ": warning: " << w.message << "\n";
    std::vector<DecodedSignal> decoded;
    std::size_t known = 0, unknown = 0, error_frames = 0, cut_off = 0;
    std::string line;
    const SourceStats st = read_frames(o->log, [&](const CanFrame& f) {
      if (f.error()) {
        ++error_frames;
        return;
      }
      const DbcMessage* m = dbc.find(f.id, f.extended());
      if (m == nullptr) {
        ++unknown;
        return;
      }
      ++known;
      cut_off += decode_frame(*m, f, &decoded).cut_off;
      line = o->json ? decoded_to_json(f, *m, decoded) : decoded_to_text(f, *m, decoded);
      line += '\n';
      std::fwrite(line.data(), 1, line.size(), stdout);
    });
    std::fflush(stdout);
    std::cerr << "decoded " << known << " of " << st.frames << " frames; unknown ids " << unknown
              << ", error frames " << error_frames << ", signals cut off by short frames " << cut_off
              << (st.byte_offsets ? ", bad objects " : ", bad lines ") << st.bad_lines << ", duplicates " << st.duplicates << ", backward time stamps "
              << st.backward << "\n";
    for (std::size_t i = 0; i < st.issues.size() && i < 10; ++i) {
      if (st.byte_offsets)
        std::cerr << o->log << ": " << issue_place(st, st.issues[i]) << ": " << st.issues[i].reason << "\n";
      else
        std::cerr << o->log << ":" << st.issues[i].line << ": " << st.issues[i].reason << "\n";
    }
  });
}

void register_replay(CLI::App& app) {
  struct Opts {
    std::string log, plant, db;
    bool realtime = false, send = false, quiet = false, no_resume = false;
    double rate = 1.0, print_period_s = 5.0;
    StoreFlags store;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* cmd = app.add_subcommand(
      "replay", "replay a recorded CAN log into a logger database, with the live comparison");
  cmd->add_option("log", o->log, "the log: " + log_format_list())->required()->check(CLI::ExistingFile);
  cmd->add_option("--plant", o->plant, "plant file (TOML): signals, geometry, table; without it raw frames only");
  cmd->add_option("--db", o->db, "logger database to write (SQLite)")->required();
  cmd->add_flag("--realtime", o->realtime, "pace the frames by their time stamps");
  cmd->add_option("--rate", o->rate, "with --realtime: speed-up factor")->check(CLI::PositiveNumber);
  cmd->add_flag("--send-suggestion", o->send, "publish the suggested speed as a frame (stored in messages)");
  cmd->add_option("--print-period-s", o->print_period_s, "log seconds between printed samples")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--quiet", o->quiet, "only the summary");
  cmd->add_flag("--no-resume", o->no_resume,
                "refuse a database that holds frames already (default: resume after its last time stamp)");
  o->store.add(cmd);
  cmd->callback([o] {
    std::unique_ptr<PlantRuntime> plant;
    if (!o->plant.empty()) plant = std::make_unique<PlantRuntime>(load_plant(o->plant));
    Store store(o->db, o->store.options());
    ReplayOptions ro;
    ro.realtime = o->realtime;
    ro.rate = o->rate;
    ro.pipeline.out = o->quiet ? nullptr : &std::cout;
    ro.pipeline.print_period_s = o->print_period_s;
    ro.pipeline.send_suggestion = o->send || (plant && plant->plant().send_suggestion);
    if (ro.pipeline.send_suggestion && (!plant || !plant->monitor().roles().suggestion.bound())) {
      throw PlantError((o->plant.empty() ? std::string("--send-suggestion") : o->plant) +
                       ": suggestion.signal: needed to send the suggested speed");
    }
    ro.resume = !o->no_resume;
    const StopSignals signals;
    ro.stop = &g_stop_replay;
    const ReplaySummary summary = replay_file(o->log, &store, plant.get(), ro);
    store.close();
    print_replay_summary(summary, std::cout);
    std::cout << "database: " << o->db << "\n";
    if (summary.interrupted) throw CommandExit{130};
  });
}

void register_status(CLI::App& app) {
  struct Opts {
    std::string db;
    std::size_t samples = 10, events = 10;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* cmd = app.add_subcommand("status", "latest samples, residuals and events of a logger database");
  cmd->add_option("--db", o->db, "logger database")->required();
  cmd->add_option("--samples", o->samples, "how many of the latest samples");
  cmd->add_option("--events", o->events, "how many of the latest events");
  cmd->callback([o] {
    const StoreSummary s = summarize_store(o->db, o->samples, o->events);
    std::cout << o->db << " (schema " << s.user_version << ")\n";
    if (!s.plant.empty()) {
      std::cout << "plant:";
      for (const auto& kv : s.plant) {
        if (kv.first == "D_mm" || kv.first == "d_mm" || kv.first == "s_mm" || kv.first == "L_m" ||
            kv.first == "name" || kv.first == "required_flow_tph" || kv.first == "table") {
          std::cout << " " << kv.first << "=" << kv.second;
        }
      }
      std::cout << "\n";
    }
    std::cout << "frames " << s.frames << " (" << s.error_frames << " error frames) over "
              << cell(s.last_t_s - s.first_t_s, 0, 1) << " s; samples " << s.samples << "; events "
              << s.events << "\n";
    if (s.samples > 0) {
      std::cout << "residuals over all samples: Q mean " << cell(s.Q_resid_mean_tph, 0, 3) << " rms "
                << cell(s.Q_resid_rms_tph, 0, 3) << " t/h;  P mean " << cell(s.P_resid_mean_kW, 0, 3)
                << " rms " << cell(s.P_resid_rms_kW, 0, 3) << " kW\n";
      std::cout << "latest samples:\n            t_s   n_rpm   Q_tph  Q_pred  Q_res    P_kW  P_pred  P_res  n_sugg\n";
      for (const Sample& x : s.latest_samples) {
        std::cout << cell(x.t_s, 15, 1) << cell(x.n_rpm, 8, 1) << cell(x.Q_tph, 8, 3) << cell(x.Q_pred_tph, 8, 3)
                  << cell(x.Q_resid_tph, 7, 3) << cell(x.P_kW, 8, 3) << cell(x.P_pred_kW, 8, 3)
                  << cell(x.P_resid_kW, 7, 3) << cell(x.n_suggested_rpm, 8, 1) << "\n";
      }
    }
    if (!s.latest_events.empty()) {
      std::cout << "latest events:\n";
      for (const Event& e : s.latest_events) {
        std::cout << cell(e.t_s, 15, 1) << "  " << e.kind << ": " << e.detail << "\n";
      }
    }
  });
}

void register_log(CLI::App& app) {
  struct Opts {
    std::string interface, db, plant;
    bool send = false, quiet = false;
    double print_period_s = 5.0;
    StoreFlags store;
#ifdef AUGER_HAVE_WEB
    HttpFlags web;
#endif
  };
  auto o = std::make_shared<Opts>();
  CLI::App* cmd = app.add_subcommand("log", "log a SocketCAN interface live into a logger database");
#ifdef AUGER_HAVE_WEB
  o->web.add(cmd, "serve the plant page on ADDRESS:PORT beside the logger (e.g. 127.0.0.1:8080)");
#endif
  cmd->add_option("--interface,-i", o->interface, "CAN interface, e.g. can0")->required();
  cmd->add_option("--db", o->db, "logger database (SQLite)")->required();
  cmd->add_option("--plant", o->plant, "plant file (TOML) for the live comparison");
  cmd->add_flag("--send-suggestion", o->send, "send the suggested speed on the bus (off by default)");
  cmd->add_option("--print-period-s", o->print_period_s, "seconds between printed samples")->check(CLI::PositiveNumber);
  cmd->add_flag("--quiet", o->quiet, "print events only at the end");
  o->store.add(cmd);
  cmd->callback([o] {
#ifdef AUGER_HAVE_WEB
    if (!o->web.http.empty()) o->web.check();
#endif
    std::unique_ptr<PlantRuntime> plant;
    if (!o->plant.empty()) plant = std::make_unique<PlantRuntime>(load_plant(o->plant));
    const int first_fd = open_can_socket(o->interface);  // a clear error now if there is no CAN
    Store store(o->db, o->store.options());
    if (plant) plant->write_plant_keys(&store);
    PipelineOptions po;
    po.out = o->quiet ? nullptr : &std::cout;
    po.print_period_s = o->print_period_s;
    po.send_suggestion = o->send || (plant && plant->plant().send_suggestion);
    if (po.send_suggestion && (!plant || !plant->monitor().roles().suggestion.bound())) {
      throw PlantError((o->plant.empty() ? std::string("--send-suggestion") : o->plant) +
                       ": suggestion.signal: needed to send the suggested speed");
    }
    // The suggestion frame goes out on the logger's socket.
    LiveLogger* live = nullptr;
    po.send = [&live](const CanFrame& f) {
      if (live != nullptr) live->send(f);
    };
    Pipeline pipeline(&store, plant.get(), po);
    LiveOptions lo;
    lo.commit_interval_s = o->store.commit_interval_s;
    int pending = first_fd;
    const std::string iface = o->interface;
    LiveLogger logger([pending, iface]() mutable -> int {
      if (pending >= 0) {
        const int fd = pending;
        pending = -1;
        return fd;
      }
      return open_can_socket(iface);
    }, &pipeline, &store, lo);
    live = &logger;
#ifdef AUGER_HAVE_WEB
    // The page shares the logger's io_context; its queries run on a worker thread of its own.
    std::unique_ptr<web::WebServer> page;
    if (!o->web.http.empty()) {
      page = o->web.start(logger.io_context(), o->db, [&logger] {
        const LiveCounters& c = logger.counters();
        return "{\"frames\":" + std::to_string(c.frames) + ",\"kernel_drops\":" + std::to_string(c.kernel_drops) +
               ",\"bad_frames\":" + std::to_string(c.bad_frames) + ",\"reopens\":" + std::to_string(c.reopens) + "}";
      });
      o->web.print_url(*page, std::cout);
    }
#endif
    logger.run();
#ifdef AUGER_HAVE_WEB
    page.reset();
#endif
    const LiveCounters& c = logger.counters();
    store.close();
    std::cout << "logged " << c.frames << " frames (" << c.kernel_stamped << " with kernel time stamps), kernel drops "
              << c.kernel_drops << ", bad frames " << c.bad_frames << ", interface restarts " << c.reopens << "\n";
  });
}

void register_bench(CLI::App& app) {
  struct Opts {
    std::size_t frames = 2000000;
    std::string db = "logger-bench.sqlite";
    bool no_live = false, force = false;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* cmd = app.add_subcommand("logger-bench", "benchmark: candump parsing and SQLite ingest (frames/s, lost)");
  cmd->add_option("--frames", o->frames, "frames per benchmark (default 2000000)");
  cmd->add_option("--db", o->db, "scratch database (replaced when an earlier bench wrote it)");
  cmd->add_flag("--no-live", o->no_live, "skip the socket-pair live path");
  cmd->add_flag("--force", o->force, "replace --db even when it is not a bench database");
  cmd->callback([o] {
    const BenchResult r = run_logger_bench(o->frames, o->db, !o->no_live, o->force);
    print_bench(r, std::cout);
    if (r.ingest_lost != 0 || r.live_lost != 0) throw CommandExit{2};
  });
}

void register_sample(CLI::App& app) {
  struct Opts {
    std::string out = "logger/sample", table;
    bool force = false;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* cmd = app.add_subcommand("sample-plant",
                                     "write the sample DBC, plant file, table and candump log of a conveyor");
  cmd->add_option("--out", o->out, "folder (default logger/sample)");
  cmd->add_option("--table", o->table, "table to generate from (default: a synthetic sample_table.augtab)");
  cmd->add_flag("--force", o->force, "overwrite files that differ from the sample (an edited plant file)");
  cmd->callback([o] {
    const SampleSpec spec;
    const SampleFiles f = write_sample(o->out, o->table, spec, o->force);
    std::cout << "wrote " << o->out << "/conveyor.dbc, plant.toml, conveyor.log (" << f.frames << " frames)"
              << (o->table.empty() ? ", sample_table.augtab" : "") << "\n";
  });
}

}  // namespace

void register_logger_commands(CLI::App& app) {
  register_decode(app);
  register_replay(app);
  register_status(app);
  register_log(app);
  register_bench(app);
  register_sample(app);
}

}  // namespace auger::cli
