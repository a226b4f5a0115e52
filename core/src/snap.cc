#include "cfplan/core/snap.h"

#include <algorithm>
#include <cmath>

#include "cfplan/core/error.h"
#include "cfplan/core/identification.h"
#include "cfplan/core/pose.h"
#include "cfplan/core/projection.h"
#include "cfplan/core/validity.h"

namespace cfplan {

std::optional<SnapResult> SnapToContact(const ContactPair& pair, const Eigen::Isometry3d& X_BA,
                                        double distance, std::string* why) {
  const double scale = pair.tolerances().scale;
  CFPLAN_THROW_UNLESS(std::isfinite(distance) && distance > 0.0 && distance < 1e-2 * scale,
                      "snap distance ", distance, " must be in (0, ", 1e-2 * scale,
                      ") model units (1% of the parts' size)");
  CFPLAN_THROW_UNLESS(IsRigidTransform(X_BA), "pose X_BA is not a finite rigid transform");
  auto fail = [&](const std::string& reason) -> std::optional<SnapResult> {
    if (why != nullptr) *why = reason;
    return std::nullopt;
  };
  ContactPairOptions wide;
  wide.relative_contact_tolerance = std::max(distance / scale, pair.tolerances().length / scale);
  wide.angular_tolerance = pair.tolerances().angle;
  const ContactPair loose(pair.moving(), pair.fixed(), wide);
  const ContactFormation cf = Identify(loose, X_BA).cf;
  if (cf.empty()) return fail("no contact within the snap distance");
  const std::optional<Eigen::Isometry3d> X = ProjectOntoContactFormation(pair, cf, X_BA);
  if (!X) return fail("the pose does not project onto CF '" + cf.ToString() + "'");
  const ValidityReport report = CheckConfiguration(pair, cf, *X);
  if (!report.valid) {
    return fail("projected onto CF '" + cf.ToString() + "', the pose identifies as '" +
                report.identified.cf.ToString() + "'" +
                (report.locally_valid ? "" : " and penetrates"));
  }
  SnapResult result;
  result.X_BA = *X;
  result.cf = cf;
  for (const Vertex& v : pair.moving().vertices()) {
    result.moved = std::max(result.moved, (*X * v.p_P - X_BA * v.p_P).norm());
  }
  if (result.moved > distance) {
    return fail("reaching CF '" + cf.ToString() + "' moves A by " + std::to_string(result.moved) +
                ", more than the snap distance");
  }
  return result;
}

}  // namespace cfplan
