#include "cfplan/planning/compliant_path.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cfplan/core/contact_constraints.h"
#include "cfplan/core/error.h"
#include "cfplan/core/logging.h"
#include "cfplan/core/pose.h"
#include "cfplan/core/projection.h"
#include "cfplan/core/validity.h"

namespace cfplan {

PathResolution DefaultPathResolution(const ContactPair& pair, double relative) {
  CFPLAN_THROW_UNLESS(relative > 0.0 && std::isfinite(relative), "path resolution: relative step ",
                      relative, " is not positive");
  const double diagonal = pair.moving().diagonal();
  PathResolution resolution;
  resolution.max_translation_step = relative * diagonal;
  resolution.max_rotation_step = resolution.max_translation_step / (0.5 * diagonal);
  return resolution;
}

PoseMetric::PoseMetric(const ContactPair& pair)
    : p_AC_(pair.moving().bounding_box().center()),
      bounding_radius_(0.5 * pair.moving().diagonal()) {}

double PoseMetric::TranslationDistance(const Eigen::Isometry3d& X,
                                       const Eigen::Isometry3d& Y) const {
  return (X * p_AC_ - Y * p_AC_).norm();
}

double PoseMetric::RotationDistance(const Eigen::Isometry3d& X, const Eigen::Isometry3d& Y) const {
  const Eigen::Quaterniond q_X(X.linear());
  const Eigen::Quaterniond q_Y(Y.linear());
  return q_X.angularDistance(q_Y);
}

double PoseMetric::Distance(const Eigen::Isometry3d& X, const Eigen::Isometry3d& Y) const {
  return TranslationDistance(X, Y) + bounding_radius_ * RotationDistance(X, Y);
}

Eigen::Isometry3d PoseMetric::Interpolate(const Eigen::Isometry3d& X, const Eigen::Isometry3d& Y,
                                          double t) const {
  if (t <= 0.0) return X;
  if (t >= 1.0) return Y;
  const Eigen::Quaterniond q_X(X.linear());
  const Eigen::Quaterniond q_Y(Y.linear());
  const Eigen::Matrix3d R = q_X.slerp(t, q_Y).normalized().toRotationMatrix();
  const Eigen::Vector3d p_BC = (1.0 - t) * (X * p_AC_) + t * (Y * p_AC_);
  Eigen::Isometry3d Z = Eigen::Isometry3d::Identity();
  Z.linear() = R;
  Z.translation() = p_BC - R * p_AC_;
  return Z;
}

bool PoseMetric::WithinResolution(const Eigen::Isometry3d& X, const Eigen::Isometry3d& Y,
                                  const PathResolution& resolution) const {
  return TranslationDistance(X, Y) <= resolution.max_translation_step &&
         RotationDistance(X, Y) <= resolution.max_rotation_step;
}

int PoseMetric::StepsNeeded(const Eigen::Isometry3d& X, const Eigen::Isometry3d& Y,
                            const PathResolution& resolution) const {
  const double by_translation = TranslationDistance(X, Y) / resolution.max_translation_step;
  const double by_rotation = RotationDistance(X, Y) / resolution.max_rotation_step;
  const double steps = std::ceil(std::max(by_translation, by_rotation));
  // Converted only within int's range (a double beyond it is undefined behaviour): an absurdly
  // fine resolution saturates, a NaN (never from validated poses) takes the most steps.
  constexpr int kMostSteps = std::numeric_limits<int>::max();
  if (std::isnan(steps) || steps >= static_cast<double>(kMostSteps)) return kMostSteps;
  return std::max(1, static_cast<int>(steps));
}

const char* CompliantPathStatusName(CompliantPathStatus status) {
  switch (status) {
    case CompliantPathStatus::kOk: return "ok";
    case CompliantPathStatus::kEndpointInvalid: return "endpoint-invalid";
    case CompliantPathStatus::kProjectionFailed: return "projection-failed";
    case CompliantPathStatus::kInvalid: return "invalid";
    case CompliantPathStatus::kStepTooLarge: return "step-too-large";
  }
  return "unknown";
}

namespace {

// The state of one path check; waypoints are appended to result->waypoints.
class PathWalker {
 public:
  PathWalker(const ContactPair& pair, const ContactFormation& cf, const PoseMetric& metric,
             const CompliantPathOptions& options, CompliantPathResult* result)
      : pair_(pair), cf_(cf), metric_(metric), options_(options), result_(result) {}

  // Projects and judges the pose between a and b at parameter t; on failure records it.
  std::optional<Eigen::Isometry3d> Intermediate(const Eigen::Isometry3d& a,
                                                const Eigen::Isometry3d& b, double t, int index) {
    ++result_->checks;
    const Eigen::Isometry3d guess = metric_.Interpolate(a, b, t);
    const std::optional<Eigen::Isometry3d> projected =
        ProjectOntoContactFormation(pair_, cf_, guess);
    if (!projected) {
      Fail(CompliantPathStatus::kProjectionFailed, index,
           internal::StrCat("projection onto ", cf_.ToString(), " failed at step ", index, " of ",
                            result_->steps, " (pose ", PoseToText(guess), ")"));
      return std::nullopt;
    }
    if (!IsValidConfiguration(pair_, cf_, *projected, options_.check_global)) {
      Fail(CompliantPathStatus::kInvalid, index,
           internal::StrCat("step ", index, " of ", result_->steps, " is not a valid ",
                            options_.check_global ? "(globally) " : "", "configuration of ",
                            cf_.ToString(), " (pose ", PoseToText(*projected), ")"));
      return std::nullopt;
    }
    return projected;
  }

  // Appends the waypoints strictly between a and b (b excluded) so that consecutive ones are
  // within the resolution, halving at most `depth` more times.
  bool Bridge(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, int depth, int index) {
    if (metric_.WithinResolution(a, b, options_.resolution)) return true;
    if (depth == 0) {
      Fail(CompliantPathStatus::kStepTooLarge, index,
           internal::StrCat("projected waypoints before step ", index, " of ", result_->steps,
                            " stay farther apart than the resolution after ",
                            options_.max_subdivision_depth, " halvings"));
      return false;
    }
    const std::optional<Eigen::Isometry3d> mid = Intermediate(a, b, 0.5, index);
    if (!mid) return false;
    if (!Bridge(a, *mid, depth - 1, index)) return false;
    result_->waypoints.push_back(*mid);
    return Bridge(*mid, b, depth - 1, index);
  }

  // True when the midpoint of the step a-b, projected onto the path's CF or onto a neighbour CF
  // of an end of the path the step touches (`before`, `after`; null for none), is a valid
  // configuration of that CF; else records the failure.
  bool MidpointValid(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b,
                     const ContactFormation* before, const ContactFormation* after, int index) {
    ++result_->checks;
    const Eigen::Isometry3d guess = metric_.Interpolate(a, b, 0.5);
    const ContactFormation* cfs[] = {&cf_, before, after};
    for (const ContactFormation* cf : cfs) {
      if (cf == nullptr) continue;
      const std::optional<Eigen::Isometry3d> projected =
          ProjectOntoContactFormation(pair_, *cf, guess);
      if (projected && IsValidConfiguration(pair_, *cf, *projected, options_.check_global)) {
        return true;
      }
    }
    Fail(CompliantPathStatus::kInvalid, index,
         internal::StrCat("the midpoint of the step before waypoint ", index,
                          " is not a valid configuration of ", cf_.ToString(), " (pose ",
                          PoseToText(guess), " before projection)"));
    return false;
  }

  void Fail(CompliantPathStatus status, int index, std::string message) {
    result_->status = status;
    result_->failure_index = index;
    result_->message = std::move(message);
  }

 private:
  const ContactPair& pair_;
  const ContactFormation& cf_;
  const PoseMetric& metric_;
  const CompliantPathOptions& options_;
  CompliantPathResult* result_;
};

// Empty when X is a valid configuration of `own` lying on `cf`'s contact equations, else why not.
std::string EndpointProblem(const ContactPair& pair, const ContactFormation& cf,
                            const ContactFormation& own, const Eigen::Isometry3d& X,
                            bool check_global) {
  const ValidityReport report = CheckConfiguration(pair, own, X, check_global);
  if (!report.valid) {
    return internal::StrCat("is not a valid ", check_global ? "(globally) " : "",
                            "configuration of ", own.ToString(), " (identified: '",
                            report.identified.cf.ToString(), "'",
                            report.locally_valid ? "" : ", local penetration",
                            check_global && !report.globally_valid ? ", overlap" : "", ")");
  }
  if (own != cf) {
    const double residual = ContactConstraintResiduals(pair, cf, X).cwiseAbs().maxCoeff();
    if (residual > kEndpointResidualFactor * pair.tolerances().length) {
      return internal::StrCat("is off the contact equations of ", cf.ToString(), " by ", residual);
    }
  }
  return "";
}

// The options with zero resolution fields defaulted, checked.
CompliantPathOptions CompleteOptions(const ContactPair& pair,
                                     const CompliantPathOptions& options_in) {
  CompliantPathOptions options = options_in;
  const PathResolution fallback = DefaultPathResolution(pair);
  if (options.resolution.max_translation_step == 0.0) {
    options.resolution.max_translation_step = fallback.max_translation_step;
  }
  if (options.resolution.max_rotation_step == 0.0) {
    options.resolution.max_rotation_step = fallback.max_rotation_step;
  }
  CFPLAN_THROW_UNLESS(
      options.resolution.max_translation_step > 0.0 && options.resolution.max_rotation_step > 0.0,
      "compliant path: resolution ", options.resolution.max_translation_step, " / ",
      options.resolution.max_rotation_step, " rad is not positive");
  CFPLAN_THROW_UNLESS(options.max_subdivision_depth >= 0, "compliant path: max_subdivision_depth ",
                      options.max_subdivision_depth, " < 0");
  return options;
}

}  // namespace

CompliantPathResult PlanCompliantPath(const ContactPair& pair, const CompliantPathRequest& request,
                                      const CompliantPathOptions& options_in) {
  CFPLAN_THROW_UNLESS(!request.cf.empty(), "compliant path: the CF is empty (no contact)");
  CFPLAN_THROW_UNLESS(IsRigidTransform(request.X_start),
                      "compliant path: the start pose is not a rigid transform");
  CFPLAN_THROW_UNLESS(IsRigidTransform(request.X_end),
                      "compliant path: the end pose is not a rigid transform");
  const CompliantPathOptions options = CompleteOptions(pair, options_in);
  const PoseMetric metric(pair);
  CompliantPathResult result;
  result.steps = metric.StepsNeeded(request.X_start, request.X_end, options.resolution);
  const ContactFormation& start_cf = request.start_cf ? *request.start_cf : request.cf;
  const ContactFormation& end_cf = request.end_cf ? *request.end_cf : request.cf;
  // Both ends in other CFs: one waypoint at least is a configuration of C, so that the path
  // shows, pose by pose, the CF it passes through.
  if (start_cf != request.cf && end_cf != request.cf) result.steps = std::max(result.steps, 2);
  PathWalker walker(pair, request.cf, metric, options, &result);

  result.checks += 2;
  std::string problem =
      EndpointProblem(pair, request.cf, start_cf, request.X_start, options.check_global);
  if (!problem.empty()) {
    walker.Fail(CompliantPathStatus::kEndpointInvalid, 0, "the start " + problem);
    return result;
  }
  problem = EndpointProblem(pair, request.cf, end_cf, request.X_end, options.check_global);
  if (!problem.empty()) {
    walker.Fail(CompliantPathStatus::kEndpointInvalid, result.steps, "the end " + problem);
    return result;
  }

  result.waypoints.push_back(request.X_start);
  for (int i = 1; i <= result.steps; ++i) {
    Eigen::Isometry3d next = request.X_end;
    if (i < result.steps) {
      const double t = static_cast<double>(i) / result.steps;
      const std::optional<Eigen::Isometry3d> projected =
          walker.Intermediate(request.X_start, request.X_end, t, i);
      if (!projected) return result;
      next = *projected;
    }
    if (!walker.Bridge(result.waypoints.back(), next, options.max_subdivision_depth, i)) {
      return result;
    }
    result.waypoints.push_back(next);
  }
  if (options.check_midpoints) {
    const int n = static_cast<int>(result.waypoints.size());
    for (int k = 1; k < n; ++k) {
      const ContactFormation* before = k == 1 && start_cf != request.cf ? &start_cf : nullptr;
      const ContactFormation* after = k == n - 1 && end_cf != request.cf ? &end_cf : nullptr;
      if (!walker.MidpointValid(result.waypoints[k - 1], result.waypoints[k], before, after, k)) {
        return result;
      }
    }
  }
  Logger().trace("compliant path in {}: {} steps, {} waypoints, {} checks", request.cf.ToString(),
                 result.steps, result.waypoints.size(), result.checks);
  return result;
}

CompliantPathResult PlanFreePath(const ContactPair& pair, const Eigen::Isometry3d& X_start,
                                 const Eigen::Isometry3d& X_end,
                                 const CompliantPathOptions& options_in) {
  CFPLAN_THROW_UNLESS(IsRigidTransform(X_start) && IsRigidTransform(X_end),
                      "free path: a pose is not a rigid transform");
  const CompliantPathOptions options = CompleteOptions(pair, options_in);
  const PoseMetric metric(pair);
  const ContactFormation free;
  CompliantPathResult result;
  result.steps = metric.StepsNeeded(X_start, X_end, options.resolution);
  result.waypoints.push_back(X_start);
  for (int i = 1; i <= result.steps; ++i) {
    const Eigen::Isometry3d X =
        i == result.steps
            ? X_end
            : metric.Interpolate(X_start, X_end, static_cast<double>(i) / result.steps);
    ++result.checks;
    if (!IsValidConfiguration(pair, free, X, true)) {
      result.status =
          i == result.steps ? CompliantPathStatus::kEndpointInvalid : CompliantPathStatus::kInvalid;
      result.failure_index = i;
      result.message = internal::StrCat("free path: step ", i, " of ", result.steps,
                                        " touches or overlaps B (pose ", PoseToText(X), ")");
      return result;
    }
    result.waypoints.push_back(X);
  }
  return result;
}

}  // namespace cfplan
