#include "test_utilities/planning_fixtures.h"

#include <algorithm>
#include <cmath>

#include <Eigen/SVD>

#include "cfplan/core/contact_constraints.h"
#include "cfplan/core/identification.h"
#include "cfplan/core/pose.h"
#include "cfplan/core/projection.h"
#include "cfplan/core/scenario.h"
#include "cfplan/core/validity.h"

namespace cfplan::testing {

std::string CubeOnLScenarioPath() {
  return std::string(CFPLAN_DATA_DIR) + "/scenarios/cube_on_l.yaml";
}

ContactPair CubeOnLPair() { return ScenarioContactPair(LoadScenario(CubeOnLScenarioPath())); }

Eigen::Isometry3d PoseAt(double x, double y, double z, double angle_z) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(angle_z, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(x, y, z);
  return X;
}

namespace {

std::string Judge(const ContactPair& pair, const ContactFormation& cf, const Eigen::Isometry3d& X,
                  bool check_global) {
  const ValidityReport report = CheckConfiguration(pair, cf, X, check_global);
  if (report.valid) return "";
  return "claimed " + cf.ToString() + ", identified '" + report.identified.cf.ToString() + "'" +
         (report.identified.degenerate.empty() ? "" : " with degenerate contacts") +
         (report.locally_valid ? "" : ", local penetration") +
         (check_global && !report.globally_valid ? ", overlap" : "") + " at " + PoseToText(X);
}

}  // namespace

::testing::AssertionResult PathIsCompliant(const ContactPair& pair,
                                           const std::vector<ClaimedWaypoint>& waypoints,
                                           double max_translation_step, double max_rotation_step,
                                           bool check_global) {
  if (waypoints.empty()) return ::testing::AssertionFailure() << "no waypoints";
  const Eigen::Vector3d p_AC = pair.moving().bounding_box().center();
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    const ClaimedWaypoint& w = waypoints[i];
    const std::string problem = Judge(pair, w.cf, w.X_BA, check_global);
    if (!problem.empty()) {
      return ::testing::AssertionFailure() << "waypoint " << i << ": " << problem;
    }
    if (i == 0) continue;
    const ClaimedWaypoint& v = waypoints[i - 1];
    const double translation = (w.X_BA * p_AC - v.X_BA * p_AC).norm();
    const double rotation =
        Eigen::AngleAxisd(v.X_BA.linear().transpose() * w.X_BA.linear()).angle();
    if (translation > max_translation_step || rotation > max_rotation_step) {
      return ::testing::AssertionFailure()
             << "waypoints " << i - 1 << " and " << i << " are " << translation << " and "
             << rotation << " rad apart (resolution " << max_translation_step << ", "
             << max_rotation_step << " rad)";
    }
    // Re-walk: the midpoint, projected onto one of the two CFs, satisfies it.
    const Eigen::Quaterniond q_v(v.X_BA.linear());
    const Eigen::Quaterniond q_w(w.X_BA.linear());
    Eigen::Isometry3d mid = Eigen::Isometry3d::Identity();
    mid.linear() = q_v.slerp(0.5, q_w).normalized().toRotationMatrix();
    mid.translation() = 0.5 * (v.X_BA * p_AC + w.X_BA * p_AC) - mid.linear() * p_AC;
    bool mid_ok = false;
    std::string mid_problem;
    for (const ContactFormation* cf : {&v.cf, &w.cf}) {
      // Free space (the empty CF) has no equations to project onto.
      const std::optional<Eigen::Isometry3d> projected =
          cf->empty() ? std::optional<Eigen::Isometry3d>(mid)
                      : ProjectOntoContactFormation(pair, *cf, mid);
      if (!projected) continue;
      mid_problem = Judge(pair, *cf, *projected, check_global);
      if (mid_problem.empty()) mid_ok = true;
    }
    if (!mid_ok) {
      return ::testing::AssertionFailure()
             << "midpoint of waypoints " << i - 1 << " (" << v.cf.ToString() << ") and " << i
             << " (" << w.cf.ToString() << ") is not valid: " << mid_problem;
    }
  }
  return ::testing::AssertionSuccess();
}

}  // namespace cfplan::testing

namespace cfplan::testing {
namespace {

Eigen::Matrix<double, Eigen::Dynamic, 6> Rows(const nlohmann::json& rows) {
  Eigen::Matrix<double, Eigen::Dynamic, 6> m(rows.size(), 6);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    for (int j = 0; j < 6; ++j) m(i, j) = rows[i][j].get<double>();
  }
  return m;
}

int Rank(const Eigen::MatrixXd& m, double relative) {
  if (m.rows() == 0) return 0;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(m);
  const Eigen::VectorXd& s = svd.singularValues();
  int rank = 0;
  for (Eigen::Index i = 0; i < s.size(); ++i) rank += s(i) > relative * s(0) ? 1 : 0;
  return rank;
}

// Empty when the poses first..last are one straight translation, else why not.
std::string StraightTranslation(const std::vector<ClaimedWaypoint>& path, int first, int last) {
  const Eigen::Vector3d a = path[first].X_BA.translation();
  const Eigen::Vector3d b = path[last].X_BA.translation();
  const double length = (b - a).norm();
  for (int i = first; i <= last; ++i) {
    const Eigen::Isometry3d& X = path[i].X_BA;
    if (!X.linear().isApprox(path[first].X_BA.linear(), 1e-12)) {
      return "pose " + std::to_string(i) + " turns";
    }
    const Eigen::Vector3d p = X.translation() - a;
    const double off =
        length > 0 ? (p - p.dot(b - a) / (length * length) * (b - a)).norm() : p.norm();
    if (off > 1e-9 * (1.0 + length)) return "pose " + std::to_string(i) + " leaves the line";
  }
  return "";
}

}  // namespace

ClaimedPlan ClaimsOf(const PlanResult& plan) {
  ClaimedPlan claims;
  for (const PlanWaypoint& w : plan.path) claims.path.push_back({w.cf, w.X_BA});
  for (const PlanWaypoint& w : plan.waypoints) claims.waypoints.push_back({w.cf, w.X_BA});
  claims.waypoint_indices = plan.waypoint_indices;
  for (const PlanSegment& s : plan.segments) {
    claims.segments.push_back({SegmentKindName(s.kind), s.cf, s.first, s.last, s.directions.o_B,
                               s.directions.constrained, s.directions.free});
  }
  return claims;
}

ClaimedPlan ClaimsOf(const ContactPair& pair, const nlohmann::json& document) {
  const auto cf = [&](const nlohmann::json& text) {
    return ContactFormation::Parse(text.get<std::string>(), &pair.moving(), &pair.fixed());
  };
  ClaimedPlan claims;
  for (const auto& w : document.at("path")) {
    claims.path.push_back({cf(w.at("cf")), PoseFromArray(w.at("pose").get<PoseArray>())});
  }
  for (const auto& w : document.at("waypoints")) {
    claims.waypoints.push_back({cf(w.at("cf")), PoseFromArray(w.at("pose").get<PoseArray>())});
    claims.waypoint_indices.push_back(w.at("path_index").get<int>());
  }
  for (const auto& s : document.at("segments")) {
    ClaimedSegment segment{s.at("kind").get<std::string>(),
                           cf(s.at("cf")),
                           s.at("first").get<int>(),
                           s.at("last").get<int>(),
                           {},
                           {},
                           {}};
    if (segment.kind == "compliant") {
      const auto& o = s.at("reference_point");
      segment.o_B = Eigen::Vector3d(o[0].get<double>(), o[1].get<double>(), o[2].get<double>());
      segment.constrained = Rows(s.at("constrained"));
      segment.free = Rows(s.at("free"));
    }
    claims.segments.push_back(std::move(segment));
  }
  return claims;
}

::testing::AssertionResult PlanIsSound(const ContactPair& pair, const ClaimedPlan& plan,
                                       const Eigen::Isometry3d& X_start,
                                       const Eigen::Isometry3d& X_goal, double max_translation_step,
                                       double max_rotation_step, bool check_global,
                                       bool compliant) {
  using ::testing::AssertionFailure;
  const ::testing::AssertionResult path =
      PathIsCompliant(pair, plan.path, max_translation_step, max_rotation_step, check_global);
  if (!path) return path;
  const int n = static_cast<int>(plan.path.size());
  if (!plan.path.front().X_BA.isApprox(X_start, 1e-12) ||
      !plan.path.back().X_BA.isApprox(X_goal, 1e-12)) {
    return AssertionFailure() << "the path does not run from the start to the goal";
  }
  if (plan.path.front().cf != Identify(pair, X_start).cf ||
      plan.path.back().cf != Identify(pair, X_goal).cf) {
    return AssertionFailure() << "the path's ends do not claim the CFs identified there";
  }
  if (plan.segments.empty() || plan.segments.front().first != 0 ||
      plan.segments.back().last != n - 1) {
    return AssertionFailure() << "the segments do not cover the path";
  }
  const double r = 0.5 * pair.moving().diagonal();
  const double tol = pair.tolerances().length;
  int approaches = 0, moves = 0;
  for (std::size_t k = 0; k < plan.segments.size(); ++k) {
    const ClaimedSegment& s = plan.segments[k];
    const std::string at =
        "segment " + std::to_string(k) + " (" + s.kind + " " + s.cf.ToString() + ")";
    if (k > 0 && s.first != plan.segments[k - 1].last)
      return AssertionFailure() << at << " is not contiguous";
    if (s.last <= s.first) return AssertionFailure() << at << " has no step";
    if (s.kind == "compliant") {
      if (s.cf.empty()) return AssertionFailure() << at << " has no CF";
      for (int i = s.first; i <= s.last; ++i) {
        const bool end = i == s.first || i == s.last;
        if (!end && plan.path[i].cf != s.cf)
          return AssertionFailure() << at << ": pose " << i << " claims another CF";
        const double residual =
            ContactConstraintResiduals(pair, s.cf, plan.path[i].X_BA).cwiseAbs().maxCoeff();
        if (residual > 1e3 * tol)
          return AssertionFailure()
                 << at << ": pose " << i << " is off its equations by " << residual;
      }
      const Eigen::Isometry3d& X = plan.path[s.first].X_BA;
      const Eigen::Vector3d o_B = X * pair.moving().bounding_box().center();
      if (!s.o_B.isApprox(o_B, 1e-12)) return AssertionFailure() << at << ": reference point";
      const Eigen::MatrixXd J = ContactConstraintJacobian(pair, s.cf, X, o_B);
      if (J.rows() != s.constrained.rows() || !J.isApprox(Eigen::MatrixXd(s.constrained), 1e-9)) {
        return AssertionFailure() << at << ": constrained directions are not the constraint rows";
      }
      Eigen::MatrixXd scaled = J;
      scaled.rightCols(3) /= r;
      const int rank = Rank(scaled, 1e-9);
      if (s.free.rows() != 6 - rank)
        return AssertionFailure() << at << ": " << s.free.rows() << " free directions, rank "
                                  << rank;
      Eigen::MatrixXd F = s.free;
      F.rightCols(3) *= r;
      if (Rank(F, 1e-6) != F.rows())
        return AssertionFailure() << at << ": free directions are dependent";
      if (s.free.rows() > 0 &&
          (J * Eigen::MatrixXd(s.free).transpose()).cwiseAbs().maxCoeff() > 1e-9 * r) {
        return AssertionFailure() << at << ": a free direction breaks a constraint";
      }
      continue;
    }
    if (!s.cf.empty()) return AssertionFailure() << at << " claims a CF";
    const std::string line = StraightTranslation(plan.path, s.first, s.last);
    if (s.kind == "guarded-approach") {
      ++approaches;
      if (k != 0 || !plan.path.front().cf.empty())
        return AssertionFailure() << at << " is not the first motion from a free start";
      if (!line.empty()) return AssertionFailure() << at << " is not straight: " << line;
    } else if (s.kind == "guarded-move") {
      ++moves;
      if (k + 1 != plan.segments.size() || !plan.path.back().cf.empty())
        return AssertionFailure() << at << " is not the last motion to a free goal";
      if (!line.empty()) return AssertionFailure() << at << " is not straight: " << line;
    } else if (s.kind != "free" || compliant) {
      return AssertionFailure() << at << ": not allowed in a " << (compliant ? "compliant" : "")
                                << " plan";
    }
  }
  if (approaches > 1 || moves > 1)
    return AssertionFailure() << approaches << " approaches, " << moves << " moves";
  // Every pose without contact lies in a motion without contact.
  for (int i = 0; i < n; ++i) {
    if (!plan.path[i].cf.empty()) continue;
    const bool inside =
        std::any_of(plan.segments.begin(), plan.segments.end(), [&](const ClaimedSegment& s) {
          return s.kind != "compliant" && s.first <= i && i <= s.last;
        });
    if (!inside)
      return AssertionFailure() << "pose " << i
                                << " has no contact outside a motion without contact";
  }
  // Waypoints: path poses at increasing indices, both ends included.
  if (plan.waypoint_indices.size() != plan.waypoints.size() || plan.waypoint_indices.empty() ||
      plan.waypoint_indices.front() != 0 || plan.waypoint_indices.back() != n - 1) {
    return AssertionFailure() << "waypoints do not include the path's ends";
  }
  for (std::size_t i = 0; i < plan.waypoints.size(); ++i) {
    const int at = plan.waypoint_indices[i];
    if ((i > 0 && at <= plan.waypoint_indices[i - 1]) || at >= n ||
        plan.waypoints[i].X_BA.matrix() != plan.path[at].X_BA.matrix() ||
        plan.waypoints[i].cf != plan.path[at].cf) {
      return AssertionFailure() << "waypoint " << i << " is not path pose " << at;
    }
  }
  return ::testing::AssertionSuccess();
}

}  // namespace cfplan::testing
