// auger table info | convert | merge | header | plot: look at, convert, join, embed and plot
// lookup tables.
#include <cstring>
#include <fstream>
#include <iostream>

#include "auger/estimator/plot.hpp"
#include "auger/estimator/table.hpp"
#include "commands.hpp"

namespace auger::cli {
namespace {

std::string default_symbol(const std::string& path) {
  std::string base = path.substr(path.find_last_of('/') + 1);
  base = base.substr(0, base.find('.'));
  std::string symbol = "auger_table_";
  for (char c : base) symbol += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return symbol;
}

}  // namespace

void register_table_commands(CLI::App& app) {
  CLI::App* table = app.add_subcommand("table", "Inspect, convert and embed lookup tables");
  table->require_subcommand(1);

  auto* info = table->add_subcommand("info", "Show a table's axes, channels and provenance");
  static std::string info_path;
  info->add_option("FILE", info_path, "table (.augtab or .csv)")->required();
  info->callback([] {
    const Table t = load_table(info_path);
    const auto bytes = read_file_bytes(info_path);
    const bool binary = bytes.size() >= 8 && std::equal(kAugtabMagic, kAugtabMagic + 8, bytes.begin());
    std::cout << info_path << ": " << (binary ? ".augtab version " + std::to_string(kAugtabVersion) : std::string("CSV"))
              << ", " << bytes.size() << " bytes";
    if (binary) {
      std::uint32_t crc = 0;
      std::memcpy(&crc, bytes.data() + 40, 4);
      char hex[16];
      std::snprintf(hex, sizeof hex, "%08x", crc);
      std::cout << ", CRC-32 " << hex << " (valid)";
    }
    std::cout << "\n" << describe_table(t);
  });

  auto* convert = table->add_subcommand("convert", "Convert between CSV and .augtab (values kept exactly)");
  static std::string in_path, out_path;
  convert->add_option("IN", in_path, "input table")->required();
  convert->add_option("OUT", out_path, "output table: .csv writes CSV, anything else .augtab")->required();
  convert->callback([] {
    const Table t = load_table(in_path);
    save_table(t, out_path);
    std::cout << "wrote " << out_path << " (" << t.point_count() << " points, " << t.channels.size()
              << " channels)\n";
  });

  auto* merge = table->add_subcommand("merge", "Join the shards of a sweep into one table");
  static std::vector<std::string> shard_paths;
  static std::string merged_path;
  merge->add_option("SHARDS", shard_paths, "tables that each hold part of the grid")->required();
  merge->add_option("-o,--output", merged_path, "merged table (.augtab or .csv)")->required();
  merge->callback([] {
    const Table merged = merge_table_files(shard_paths);
    save_table(merged, merged_path);
    std::cout << "wrote " << merged_path << ": " << merged.point_count() << " points from "
              << shard_paths.size() << " tables\n";
  });

  auto* header = table->add_subcommand("header", "Write a table as a C header (const array) for firmware");
  static std::string header_in, header_out, symbol;
  header->add_option("FILE", header_in, "input table")->required();
  header->add_option("-o,--output", header_out, "header to write (FILE.h)")->required();
  header->add_option("--symbol", symbol, "name of the array (default: auger_table_<file name>)");
  header->callback([] {
    const Table t = load_table(header_in);
    const std::string name = symbol.empty() ? default_symbol(header_in) : symbol;
    const auto blob = encode_augtab(t);
    const std::string text = format_c_header(blob, name, header_in.substr(header_in.find_last_of('/') + 1));
    std::ofstream out(header_out, std::ios::trunc);
    out << text;
    if (!out.flush()) throw TableError(header_out + ": cannot write");
    std::cout << "wrote " << header_out << ": " << name << "[" << blob.size() << "]\n";
  });

  auto* plot = table->add_subcommand("plot", "Plot Q and P against speed, one line per construction of the grid");
  static std::string plot_in, plot_png, plot_title;
  plot->add_option("FILE", plot_in, "table (.augtab or .csv) with the axis n_rpm")->required();
  plot->add_option("--png", plot_png, "PNG to write")->required();
  plot->add_option("--title", plot_title, "plot title (default: the file name)");
  plot->callback([] {
    const std::vector<SpeedCurve> curves = speed_curves_from_table(load_table(plot_in));
    plot_speed_curves(curves, plot_png, plot_title.empty() ? plot_in : plot_title);
    std::cout << "plot: " << plot_png << " (" << curves.size() << " construction" << (curves.size() == 1 ? "" : "s")
              << ")\n";
  });
}

}  // namespace auger::cli
