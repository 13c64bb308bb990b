#include "ipol_trials.h"

#include <algorithm>
#include <cstdlib>

namespace pdr_fusion {
namespace test {

std::vector<std::string> ipolTrialNames(const std::string& compiled_datasets_dir,
                                        std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  const char* env = std::getenv("PDR_DATASETS_DIR");
  dir = fs::path(env && *env ? env : compiled_datasets_dir) / "ipol-gait-dev";
  std::vector<std::string> names;
  if (!fs::is_directory(dir)) return names;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string f = e.path().filename().string();
    if (f.size() > 5 && f.substr(f.size() - 5) == ".json") {
      names.push_back(f.substr(0, f.size() - 5));
    }
  }
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace test
}  // namespace pdr_fusion
