#include "cfplan/core/validity.h"
#include "cfplan/core/logging.h"

#include <spdlog/spdlog.h>

#include "cfplan/core/penetration.h"

namespace cfplan {

ValidityReport CheckConfiguration(const ContactPair& pair, const ContactFormation& cf,
                                  const Eigen::Isometry3d& X_BA, bool check_global) {
  ValidityReport report;
  report.identified = Identify(pair, X_BA);
  report.cf_matches = report.identified.cf == cf;
  report.locally_valid = !HasLocalPenetration(pair, cf, X_BA);
  report.valid = report.cf_matches && report.identified.degenerate.empty() && report.locally_valid;
  if (check_global) {
    report.globally_valid = !HasGlobalOverlap(pair, X_BA);
    report.valid = report.valid && report.globally_valid;
  }
  if (Logger().should_log(spdlog::level::trace)) {
    Logger().trace("CheckConfiguration '{}': identified '{}', local {}, global {}", cf.ToString(),
                   report.identified.cf.ToString(), report.locally_valid, report.globally_valid);
  }
  return report;
}

bool IsValidConfiguration(const ContactPair& pair, const ContactFormation& cf,
                          const Eigen::Isometry3d& X_BA, bool check_global) {
  // The same verdict as CheckConfiguration's. The local penetration test goes first: it costs
  // about 0.4 of an identification, and a candidate that penetrates (most rejected jumps of the
  // sampler, e.g. a face pushed over a concave rim) is then rejected without one.
  if (HasLocalPenetration(pair, cf, X_BA)) return false;
  const Identification identified = Identify(pair, X_BA);
  return identified.cf == cf && identified.degenerate.empty() &&
         (!check_global || !HasGlobalOverlap(pair, X_BA));
}

}  // namespace cfplan
