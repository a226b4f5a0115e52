#include "test_utilities/sampling_fixtures.h"

#include <algorithm>
#include <cstdlib>
#include <sstream>

#include <gtest/gtest.h>

#include "cfplan/core/constants.h"
#include "cfplan/core/contact_constraints.h"
#include "cfplan/core/pose.h"
#include "cfplan/core/projection.h"
#include "cfplan/core/validity.h"
#include "test_utilities/sanitizer.h"

namespace cfplan::sampling_testing {
namespace {
constexpr double kLookupTolerance = 1e-6;  // relative to the model's diagonal
}

ElementRef FaceAt(const Polyhedron& P, const Eigen::Vector3d& n_P, const Eigen::Vector3d& p_P) {
  const double tol = kLookupTolerance * P.diagonal();
  for (FaceIndex f(0); f < P.num_faces(); ++f) {
    const Face& face = P.face(f);
    if ((face.n_P - n_P.normalized()).norm() < 1e-9 &&
        std::abs(face.n_P.dot(p_P) - face.offset) < tol)
      return ElementRef::Face(f);
  }
  ADD_FAILURE() << "no face with normal " << n_P.transpose() << " through " << p_P.transpose()
                << " in " << P.name();
  return ElementRef::Face(FaceIndex(0));
}

ElementRef VertexAt(const Polyhedron& P, const Eigen::Vector3d& p_P) {
  const double tol = kLookupTolerance * P.diagonal();
  for (VertexIndex v(0); v < P.num_vertices(); ++v)
    if ((P.vertex(v).p_P - p_P).norm() < tol) return ElementRef::Vertex(v);
  ADD_FAILURE() << "no vertex at " << p_P.transpose() << " in " << P.name();
  return ElementRef::Vertex(VertexIndex(0));
}

ElementRef EdgeAt(const Polyhedron& P, const Eigen::Vector3d& p, const Eigen::Vector3d& q) {
  const ElementRef a = VertexAt(P, p), b = VertexAt(P, q);
  const EdgeIndex e = P.FindEdge(a.vertex(), b.vertex());
  if (!e.is_valid()) {
    ADD_FAILURE() << "no edge " << p.transpose() << " - " << q.transpose() << " in " << P.name();
    return ElementRef::Edge(EdgeIndex(0));
  }
  return ElementRef::Edge(e);
}

Eigen::Matrix3d Rot(const Eigen::Vector3d& axis, double degrees) {
  return Eigen::AngleAxisd(degrees * kPi / 180.0, axis.normalized()).toRotationMatrix();
}

Eigen::Isometry3d MakePose(const Eigen::Matrix3d& R, const Eigen::Vector3d& t) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R;
  X.translation() = t;
  return X;
}

bool FindSeed(const ContactPair& pair, const ContactFormation& cf, const Eigen::Isometry3d& guess,
              Eigen::Isometry3d* seed, int tries, std::uint64_t rng_seed) {
  RandomGenerator rng(rng_seed);
  const double scale = pair.moving().diagonal();
  for (int i = 0; i < tries; ++i) {
    Eigen::Isometry3d X = guess;
    if (i > 0) {
      const double grow = static_cast<double>(i) / tries;
      Eigen::Vector3d w(rng.Normal(), rng.Normal(), rng.Normal());
      const Eigen::Vector3d t(rng.Normal(), rng.Normal(), rng.Normal());
      w *= 0.3 * grow;
      const Eigen::Vector3d o = guess * pair.moving().bounding_box().center();
      const Eigen::Matrix3d R = w.norm() > 0
                                    ? Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix()
                                    : Eigen::Matrix3d::Identity();
      X.linear() = R * guess.linear();
      X.translation() = o + 0.1 * grow * scale * t + R * (guess.translation() - o);
    }
    const std::optional<Eigen::Isometry3d> P = ProjectOntoContactFormation(pair, cf, X);
    if (P && CheckConfiguration(pair, cf, *P).valid) {
      *seed = *P;
      return true;
    }
  }
  return false;
}

BatchVerdict CheckBatch(const ContactPair& pair, const ContactFormation& cf,
                        const std::vector<Eigen::Isometry3d>& samples, bool global) {
  BatchVerdict v;
  v.count = static_cast<int>(samples.size());
  for (const Eigen::Isometry3d& X : samples) {
    const ValidityReport r = CheckConfiguration(pair, cf, X, global);
    if (!r.valid) {
      if (v.invalid == 0) {
        std::ostringstream out;
        const PoseArray a = PoseToArray(X);
        out << "identified '" << r.identified.cf.ToString() << "' ("
            << r.identified.degenerate.size() << " degenerate), locally_valid " << r.locally_valid
            << ", globally_valid " << r.globally_valid << " at [";
        for (double x : a) out << x << " ";
        out << "]";
        v.first_failure = out.str();
      }
      ++v.invalid;
    }
  }
  return v;
}

int SamplingTestCount(int fallback) {
  const char* env = std::getenv("CFPLAN_SAMPLING_TEST_COUNT");
  if (env != nullptr && std::atoi(env) > 0) return std::atoi(env);
  // Sanitizer builds run ~10x slower.
  return testing::SanitizerBuild() ? std::max(1, fallback / 10) : fallback;
}

namespace {

// True when p (2D) lies in the polygon with holes `loops` (even-odd rule).
bool InLoops(const std::vector<std::vector<Eigen::Vector2d>>& loops, const Eigen::Vector2d& p) {
  bool inside = false;
  for (const auto& loop : loops) {
    for (std::size_t i = 0, j = loop.size() - 1; i < loop.size(); j = i++) {
      const Eigen::Vector2d& a = loop[j];
      const Eigen::Vector2d& b = loop[i];
      if ((a.y() > p.y()) != (b.y() > p.y()) &&
          p.x() < a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y())) {
        inside = !inside;
      }
    }
  }
  return inside;
}

}  // namespace

// The fraction of A's face of the f-f PC of `cf` at X_BA that lies over B's face, on a grid of
// points over A's face triangles (B's face is horizontal here: the L's floor, normal +z).
double FootprintOverlapFraction(const ContactPair& pair, const ContactFormation& cf,
                                const Eigen::Isometry3d& X_BA) {
  const PrincipalContact& pc = cf[0];
  const Polyhedron& A = pair.moving();
  const Polyhedron& B = pair.fixed();
  std::vector<std::vector<Eigen::Vector2d>> loops;
  for (const auto& loop : B.face(pc.b.face()).loops) {
    loops.emplace_back();
    for (VertexIndex v : loop) loops.back().push_back(B.vertex(v).p_P.head<2>());
  }
  double inside = 0.0, total = 0.0;
  constexpr int kSteps = 40;
  for (const auto& tri : A.face(pc.a.face()).triangles) {
    const Eigen::Vector3d p0 = X_BA * A.vertex(tri[0]).p_P, p1 = X_BA * A.vertex(tri[1]).p_P,
                          p2 = X_BA * A.vertex(tri[2]).p_P;
    const double area = 0.5 * (p1 - p0).cross(p2 - p0).norm();
    for (int i = 0; i < kSteps; ++i) {
      for (int j = 0; i + j < kSteps; ++j) {
        const double u = (i + 1.0 / 3.0) / kSteps, v = (j + 1.0 / 3.0) / kSteps;
        const Eigen::Vector3d q = p0 + u * (p1 - p0) + v * (p2 - p0);
        total += area;
        if (InLoops(loops, q.head<2>())) inside += area;
      }
    }
  }
  return inside / total;
}

}  // namespace cfplan::sampling_testing
