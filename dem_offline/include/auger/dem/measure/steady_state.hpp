#pragma once
/// Steady state from a time series, with no fixed guess of run length: a run is cut into blocks
/// of simulated time, each block gives the mean of every channel (flow, torque, ...), and the
/// run is steady once the two halves of the latest window of blocks agree. Measurement then
/// starts with the second half of that window and lasts until every channel's mean is known to the standard error
/// asked for (batch means over the measured blocks) and the measured window's own halves agree
/// (else its older half is dropped, so a slow trend that the first window's noise hid cannot
/// stay in the mean), or the run reaches its time limit.
#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "auger/dem/errors.hpp"
#include "auger/dem/measure/measure.hpp"

namespace auger::dem {

struct SteadyStateOptions {
  double block_s = 0.1;             ///< simulated time per block, s
  std::size_t window_blocks = 10;   ///< blocks in the trend test (even, >= 4)
  double rel_tol = 0.03;            ///< the halves' means may differ by this fraction of the mean ...
  std::vector<double> abs_tol;      ///< ... or by this much per channel (for means near zero); default 0
  double min_warmup_s = 0.0;        ///< no onset before this time, s
  double min_measure_s = 0.0;       ///< measure at least this long, s
  double target_rel_se = 0.01;      ///< wanted standard error of each mean, as a fraction of it ...
  std::vector<double> abs_se;       ///< ... or absolute per channel; default 0
  double max_s = 10.0;              ///< give up after this much simulated time, s
  std::size_t batches = 8;          ///< batch means for the standard errors
};

/// A bad option (an InputError, errors.hpp): `field` names it, so that a reader of a file can
/// point at its line.
struct InvalidSteadyState : BadInput<std::invalid_argument> {
  InvalidSteadyState(std::string field_name, const std::string& what)
      : BadInput<std::invalid_argument>(what), field(std::move(field_name)) {}
  std::string field;
};

/// Checks the options; throws InvalidSteadyState naming the field.
void validate(const SteadyStateOptions& o, std::size_t channels);

/// What the detector concluded.
struct SteadyStateResult {
  bool settled = false;      ///< an onset was found
  bool precise = false;      ///< every channel reached its standard-error target
  double onset_s = 0.0;      ///< start of the measured window, s
  double measure_s = 0.0;    ///< length of the measured window, s
  double total_s = 0.0;      ///< simulated time seen, s
  std::vector<SeriesStats> channels;  ///< statistics of the block means over the measured window
  std::vector<std::vector<double>> measured;  ///< [channel][block]: the block means of that window
  std::size_t batches = 0;                    ///< batches of the standard errors
  /// Mean of channel num over the mean of channel den, with its standard error over the same
  /// batches (ratio_of_means): power over flow, the energy per mass.
  SeriesStats ratio(std::size_t num, std::size_t den) const;
  /// One line for a log: settled or not, onset, measured time, relative standard errors.
  std::string describe(const std::vector<std::string>& names) const;
};

/// Feed block means in time order; ask done() after each.
class SteadyStateDetector {
 public:
  SteadyStateDetector(SteadyStateOptions options, std::size_t channels);

  /// One block's channel means; `t_end_s` the simulated time at its end.
  void add_block(double t_end_s, const std::vector<double>& means);
  bool settled() const { return onset_block_ != kNone; }
  /// Settled and precise enough, or out of time.
  bool done() const;
  SteadyStateResult result() const;
  const SteadyStateOptions& options() const { return o_; }

 private:
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  bool halves_agree(std::size_t first, std::size_t end, double z) const;
  bool precise() const;
  SeriesStats stats(std::size_t channel) const;

  SteadyStateOptions o_;
  std::size_t channels_;
  std::vector<std::vector<double>> blocks_;  // [channel][block]
  std::vector<double> t_end_;
  std::size_t onset_block_ = kNone;
};

}  // namespace auger::dem
