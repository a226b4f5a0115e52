#include "cfplan/core/validity.h"

#include <spdlog/spdlog.h>

#include "cfplan/core/penetration.h"

namespace cfplan {

ValidityReport CheckConfiguration(const ContactPair& pair, const ContactFormation& cf,
                                  const Eigen::Isometry3d& X_BA, bool check_global) {
  ValidityReport report;
  report.identified = Identify(pair, X_BA);
  report.cf_matches = report.identified.cf == cf;
  report.locally_valid = !HasLocalPenetration(pair, cf, X_BA);
  report.valid = report.cf_matches && report.locally_valid;
  if (check_global) {
    report.globally_valid = !HasGlobalOverlap(pair, X_BA);
    report.valid = report.valid && report.globally_valid;
  }
  if (spdlog::should_log(spdlog::level::trace)) {
    spdlog::trace("CheckConfiguration '{}': identified '{}', local {}, global {}", cf.ToString(),
                  report.identified.cf.ToString(), report.locally_valid, report.globally_valid);
  }
  return report;
}

}  // namespace cfplan
