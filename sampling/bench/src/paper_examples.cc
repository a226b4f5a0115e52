#include "cfplan/bench/paper_examples.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cfplan/core/constants.h"
#include "cfplan/core/error.h"
#include "cfplan/core/identification.h"
#include "cfplan/core/mesh_import.h"
#include "cfplan/core/primitives.h"
#include "cfplan/core/validity.h"

namespace cfplan {
namespace {

using Eigen::Vector3d;

Eigen::Matrix3d Rot(const Vector3d& axis, double degrees) {
  return Eigen::AngleAxisd(degrees * kPi / 180.0, axis.normalized()).toRotationMatrix();
}

Eigen::Isometry3d Pose(const Eigen::Matrix3d& R, const Vector3d& t) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R;
  X.translation() = t;
  return X;
}

// Translation putting the lowest point of R*A at x = x_lo and z = z_lo, at the given y.
Vector3d PushTo(const Polyhedron& A, const Eigen::Matrix3d& R, double x_lo, double z_lo, double y) {
  double mx = std::numeric_limits<double>::infinity(), mz = mx;
  for (const Vertex& v : A.vertices()) {
    mx = std::min(mx, (R * v.p_P).x());
    mz = std::min(mz, (R * v.p_P).z());
  }
  return Vector3d(x_lo - mx, y, z_lo - mz);
}

}  // namespace

std::vector<PaperExample> PaperTable2Examples(const std::string& data_dir) {
  const std::string dir = data_dir + "/models/paper/";
  const Polyhedron cube = LoadPolyhedron(dir + "cube.obj");
  const Polyhedron l_shape = LoadPolyhedron(dir + "l_shape.obj");
  const Polyhedron bar = LoadPolyhedron(dir + "bar.obj");
  const Polyhedron slanted_l =
      MakePrism({{0, 0}, {80, 0}, {80, 20}, {30, 20}, {10, 80}, {0, 80}}, 80, "slanted_l");
  const Polyhedron knife_l = MakePrism(
      {{0, 0}, {80, 0}, {80, 20}, {20, 20}, {20, 26}, {30, 30}, {20, 34}, {20, 80}, {0, 80}}, 80,
      "knife_l");
  auto cube_l = std::make_shared<const ContactPair>(cube, l_shape);
  const double s2 = std::sqrt(2.0), s3 = std::sqrt(3.0);

  std::vector<PaperExample> out;
  auto add = [&](std::string name, std::string figure, int dof, double t_conv, double t_res,
                 bool hybrid, std::shared_ptr<const ContactPair> pair,
                 const Eigen::Isometry3d& seed, const std::string& types) {
    PaperExample e;
    e.name = std::move(name);
    e.figure = std::move(figure);
    e.paper_dof = dof;
    e.paper_seconds_converge = t_conv;
    e.paper_seconds_resample = t_res;
    e.hybrid = hybrid;
    e.pair = std::move(pair);
    e.seed_X_BA = seed;
    e.cf = Identify(*e.pair, seed).cf;
    CFPLAN_THROW_UNLESS(
        e.cf.TypeSummary() == types && CheckConfiguration(*e.pair, e.cf, seed).valid,
        "paper example ", e.name, ": the seed identifies as '", e.cf.ToString(), "', not a valid ",
        types);
    out.push_back(std::move(e));
  };

  add("{f-f}", "Fig. 10(a)", 3, 0.23, 0.23, false, cube_l,
      Pose(Eigen::Matrix3d::Identity(), Vector3d(50, 40, 30)), "f-f");
  add("{e-f}", "Fig. 10(b)", 4, 0.25, 0.25, false, cube_l,
      Pose(Rot(Vector3d::UnitX(), 45), Vector3d(50, 40, 20 + 10 * s2)), "e-f");
  {
    const Eigen::Matrix3d R =
        Eigen::Quaterniond::FromTwoVectors(Vector3d(-1, -1, -1), Vector3d(0, 0, -1))
            .toRotationMatrix();
    add("{v-f}", "Fig. 10(c)", 5, 0.45, 0.45, false, cube_l,
        Pose(R, Vector3d(50, 40, 20 + 10 * s3)), "v-f");
  }
  {
    // A cube edge crossing the outer top edge of the L's floor.
    const Vector3d d = Vector3d(1, 0, -1).normalized(), n = Vector3d(1, 0, 1).normalized();
    const Vector3d e1 = Vector3d::UnitX(), e2 = Vector3d(0, -1, -1).normalized();
    Eigen::Matrix3d E, F;
    E << e1, e2, e1.cross(e2);
    F << d, -n, d.cross(-n);
    const Eigen::Matrix3d R = F * E.transpose();
    add("{e-e-c}", "Fig. 10(d)", 5, 0.45, 0.45, false, cube_l,
        Pose(R, Vector3d(80, 40, 20) - R * Vector3d(0, -10, -10)), "e-e-c");
  }
  add("{f-f, f-f}", "Fig. 11(a)", 1, 6.7, 6.7, false, cube_l,
      Pose(Eigen::Matrix3d::Identity(), Vector3d(30, 40, 30)), "f-f+f-f");
  {
    // Two non-parallel line PCs: a cube edge on the floor, a perpendicular one on a slanted wall.
    auto pair = std::make_shared<const ContactPair>(cube, slanted_l);
    const Vector3d n_wall = Vector3d(60, 0, 20).normalized();
    const Vector3d d1(std::cos(0.4), std::sin(0.4), 0);
    const Vector3d d2 = d1.cross(n_wall).normalized();
    Eigen::Matrix3d R;
    R << d1, d2, d1.cross(d2);
    Eigen::Isometry3d X = Pose(R, PushTo(cube, R, -1e9, 20, 40));
    X.translation().x() = 30;
    double m = std::numeric_limits<double>::infinity();
    for (const Vertex& v : cube.vertices()) m = std::min(m, n_wall.dot(X * v.p_P));
    X.translation().x() -= (m - n_wall.dot(Vector3d(30, 0, 20))) / n_wall.x();
    add("{e-f, e-f}", "Fig. 11(b)", 1, 1.5, 1.5, false, pair, X, "e-f+e-f");
  }
  {
    auto pair = std::make_shared<const ContactPair>(cube, knife_l);
    const Eigen::Matrix3d R = Rot(Vector3d::UnitZ(), 30);
    add("{e-e-c, f-f}", "Fig. 11(c)", 2, 3.7, 3.8, true, pair, Pose(R, PushTo(cube, R, 30, 20, 40)),
        "e-e-c+f-f");
  }
  {
    // The bar's end edge on the floor, its face leaning on the top edge of the L's wall.
    auto pair = std::make_shared<const ContactPair>(bar, l_shape);
    const Eigen::Vector2d foot(60, 20), top(20, 80);
    const Eigen::Vector2d dir = (top - foot).normalized();
    const Eigen::Matrix3d R =
        Eigen::AngleAxisd(std::atan2(-dir.y(), dir.x()), Vector3d::UnitY()).toRotationMatrix();
    add("{e-f, f-e}", "Fig. 11(d)", 2, 61.1, 56.1, true, pair,
        Pose(R, Vector3d(foot.x(), 40, foot.y()) - R * Vector3d(-50, 0, 10)), "e-f+f-e");
  }
  {
    const Eigen::Matrix3d R = Rot(Vector3d::UnitZ(), 20) * Rot(Vector3d::UnitX(), 45);
    add("{v-f, e-f}", "Fig. 11(e)", 3, 50.4, 50.9, true, cube_l,
        Pose(R, PushTo(cube, R, 20, 20, 40)), "e-f+v-f");
  }
  {
    const Eigen::Matrix3d R =
        Rot(Vector3d::UnitZ(), 20) * Rot(Vector3d::UnitX(), 30) * Rot(Vector3d::UnitY(), 15);
    add("{v-f, v-f}", "Fig. 11(f)", 4, 34.7, 40.4, true, cube_l,
        Pose(R, PushTo(cube, R, 20, 20, 40)), "v-f+v-f");
  }
  return out;
}

}  // namespace cfplan
