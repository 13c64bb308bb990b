// The trials of ../shared/datasets/ipol-gait-dev for the tests: their names (the .json files,
// sorted) and the folder. The environment variable PDR_DATASETS_DIR overrides the compiled-in
// location (worktrees).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace pdr_fusion {
namespace test {

// `dir` is set to <datasets>/ipol-gait-dev; empty when that folder is absent.
std::vector<std::string> ipolTrialNames(const std::string& compiled_datasets_dir,
                                        std::filesystem::path& dir);

}  // namespace test
}  // namespace pdr_fusion
