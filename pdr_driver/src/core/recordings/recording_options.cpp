// The recording formats' command-line options (recording_options.h).
#include "pdr_driver/recording_options.h"

namespace pdr_driver {

const char* const kRecordingOptionsHelp =
    "    --rate HZ                  witmotion-log: the module's sample rate (needed unless the\n"
    "                               log has 0x50 time frames)\n"
    "    --accel-range-g G --gyro-range-dps D --mag-tesla-per-lsb S   witmotion-log: the\n"
    "                               module's ranges (defaults 16, 2000, 1e-7)\n"
    "    --xsens-mag-field-ut F     xsens: local field strength [uT] to scale the normalised\n"
    "                               Mag_*; without it the magnetometer is not read\n"
    "    --uncalibrated             indoor-location: the TYPE_*_UNCALIBRATED streams instead\n";

bool RecordingCommandLine::take(CommandLine& cli) {
  const std::string flag = cli.arg();
  RecordingOption option;
  if (cli.is("--time-offset")) {  // every format's
    time_offset_ = cli.number(0.0, 4e9);
    return true;
  } else if (cli.is("--rate")) {
    option = kRateOption;
    options_.rate = cli.number(0.0, 10000.0);
  } else if (cli.is("--accel-range-g")) {
    option = kWitmotionRangesOption;
    options_.witmotion.accel_g = cli.number(1.0, 1000.0);
  } else if (cli.is("--gyro-range-dps")) {
    option = kWitmotionRangesOption;
    options_.witmotion.gyro_dps = cli.number(1.0, 1e5);
  } else if (cli.is("--mag-tesla-per-lsb")) {
    option = kWitmotionRangesOption;
    options_.witmotion.mag_tesla_per_lsb = cli.number(1e-12, 1e-3);
  } else if (cli.is("--xsens-mag-field-ut")) {
    option = kXsensMagFieldOption;
    options_.xsens.mag_field_tesla = cli.number(0.0, 1e4) * 1e-6;
  } else if (cli.is("--uncalibrated")) {
    option = kUncalibratedOption;
    options_.indoor_location.uncalibrated = true;
  } else if (isCsvOption(flag)) {
    option = kCsvOption;
    std::string error;
    applyCsvOption(flag, cli.value(), options_.csv, &error);
    if (!error.empty()) cli.fail(error);
  } else {
    return false;
  }
  if (!given(option)) given_.emplace_back(option, flag);
  return true;
}

void RecordingCommandLine::check(const std::string& format, const CommandLine& cli) const {
  for (const auto& [option, flag] : given_) {
    const std::string mismatch = optionMismatch(format, option, flag);
    if (!mismatch.empty()) cli.fail(mismatch);
  }
}

bool RecordingCommandLine::given(RecordingOption option) const {
  for (const auto& g : given_)
    if (g.first == option) return true;
  return false;
}

std::string RecordingCommandLine::errorOf(const ReadResult& r, const std::string& format) {
  using S = ReadResult::Setting;
  if (r.setting == S::kRate && optionMismatch(format, kRateOption, "").empty())
    return r.error + ": --rate HZ";
  if (r.setting == S::kPressureUnit && optionMismatch(format, kCsvOption, "").empty())
    return r.error + "; set --pressure-unit";
  return r.error;
}

}  // namespace pdr_driver
