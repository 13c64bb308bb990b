#include "pdr_localization/run_pooling.h"

namespace pdr_localization {

std::vector<PooledEstimate> poolWalks(const std::vector<WalkErrors>& walks) {
  std::vector<std::string> names;
  for (const WalkErrors& w : walks)
    for (const EstimateErrors& e : w.estimates) {
      bool known = false;
      for (const std::string& n : names) known = known || n == e.name;
      if (!known) names.push_back(e.name);
    }
  std::vector<PooledEstimate> out;
  for (const std::string& name : names) {
    PooledEstimate p;
    p.name = name;
    std::vector<double> all, medians;
    for (const WalkErrors& w : walks)
      for (const EstimateErrors& e : w.estimates) {
        if (e.name != name || e.errors.empty()) continue;
        ++p.walks;
        all.insert(all.end(), e.errors.begin(), e.errors.end());
        medians.push_back(percentile(e.errors, 0.5));
      }
    p.pooled = errorFigures(all);
    p.median_of_medians = percentile(medians, 0.5);
    out.push_back(p);
  }
  return out;
}

}  // namespace pdr_localization
