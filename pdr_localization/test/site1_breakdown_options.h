// The options site1_breakdown takes, in one table: its usage text and the check of its arguments
// by pdr_driver::CommandLine's convention (--help / -h print the usage and exit 0; an unknown
// option, a missing or malformed value exits 2 naming it). The breakdown reads the values from
// argv itself once they have passed.
#pragma once

#include <string>

namespace pdr_localization {
namespace site1 {

// The usage text: one line per option.
std::string breakdownUsage();

// Checks argv against the options (exits as above) and returns DATASET_DIR, which must be the
// first argument (the breakdown reads the options from argv[2] on).
std::string checkBreakdownArguments(int argc, const char* const* argv);

}  // namespace site1
}  // namespace pdr_localization
