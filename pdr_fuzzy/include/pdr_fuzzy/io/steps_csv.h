// One walk's step features from a CSV file (the offline runner's steps.csv, or a user's own):
// what ./pdr tune-step-length reads with --walk FILE.csv:DISTANCE. Not in the core: it quotes
// the file's text and reads its numbers as the suite's other readers do (pdr_driver's
// printable_text.h and decimal_number.h). No ROS.
#pragma once

#include <string>

#include "pdr_fuzzy/step_length_tuning.h"

namespace pdr_fuzzy {

// A header line naming the columns t, frequency [Hz] and strength [m/s], optionally
// vertical_p2p [m/s^2] (any order, extra columns ignored), then one step per line; blank lines
// and lines starting with '#' are skipped, a leading UTF-8 byte-order mark is read past.
// Numbers in decimal only (not "1.", hexadecimal, inf, nan). Throws RuleBaseError naming the
// file, the line and the column, with the offending text quoted printably.
Walk readStepsCsv(const std::string& path, double distance);

}  // namespace pdr_fuzzy
