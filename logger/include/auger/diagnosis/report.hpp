#pragma once
/// The diagnosis report: a Markdown page with PNG plots (gnuplot, run as a process on a
/// generated script): residuals of the model against speed, time, hopper level and operating
/// hours, before and after the fitted effects, and measured data, the model and the extended
/// model side by side.
#include <string>

#include "auger/diagnosis/diagnose.hpp"

namespace auger::diagnosis {

struct ReportInfo {
  std::string model_name;     ///< what the model was (the table's path or the method)
  std::string measured_name;  ///< the measured record's path
  std::string gnuplot = "gnuplot";  ///< the program to run
};

/// Writes DIR/report.md, DIR/*.dat and DIR/*.png (DIR is created). Returns false when gnuplot
/// could not make the plots (the Markdown and the data are written anyway, and say so).
/// Throws MeasuredError when DIR cannot be written.
bool write_report(const std::string& dir, const Table& model, const MeasuredRecord& record,
                  const DiagnoseOptions& options, const Diagnosis& diagnosis, const ReportInfo& info);

}  // namespace auger::diagnosis
