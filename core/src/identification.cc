#include "cfplan/core/identification.h"
#include "cfplan/core/logging.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <utility>
#include <vector>

#include <spdlog/spdlog.h>

#include "cfplan/core/error.h"
#include "cfplan/core/stamped_set.h"
#include "collision_data.h"
#include "near_triangle_pairs.h"
#include "touch_context.h"

namespace cfplan {
namespace {

using internal::BvhRootsWithin;
using internal::TouchContext;
using internal::VisitNearTrianglePairs;

using IndexPair = std::pair<int, int>;
using Triangle = std::array<Eigen::Vector3d, 3>;

// The candidate reach of the broad phase, relative to the contact tolerance: the predicates
// accept points within the tolerance of an element in the plane and across it, so two touching
// elements are within sqrt(2) tol; twice that leaves room for rounding.
constexpr double kRelativeCandidateReach = 2.0;

// Parts with at most this many triangle pairs have them tested one by one (box against box)
// instead of by the BVH descent, which costs more than it saves on a few dozen triangles.
constexpr std::size_t kMaxDirectTrianglePairs = 1024;

Eigen::AlignedBox3d Grown(Eigen::AlignedBox3d box, double by) {
  box.min().array() -= by;
  box.max().array() += by;
  return box;
}

// Distinct element indices (VertexIndex, EdgeIndex or FaceIndex) in the order added, with
// constant-time membership; reused across queries.
template <typename Index>
class IdSet {
 public:
  // Empties the set for ids in [0, universe).
  void Reset(int universe) {
    members_.Clear(universe);
    if (static_cast<int>(slot_.size()) < universe) slot_.resize(universe);
    ids.clear();
  }
  void Add(Index id) {
    if (!members_.Insert(id)) return;
    slot_[id] = static_cast<int>(ids.size());
    ids.push_back(id);
  }
  // The position of `id` in `ids`.
  int Slot(Index id) const {
    CFPLAN_DEMAND(members_.Contains(id), "element ", id, " is not in the set");
    return slot_[id];
  }

  std::vector<Index> ids;

 private:
  StampedSet members_;
  std::vector<int> slot_;
};

// The elements of one part near the other at a pose, placed in B's frame, with their boxes grown
// by the tolerance: per element its position (vertices) or box (edges, faces) and plane (faces).
struct NearElements {
  IdSet<VertexIndex> vertices;
  IdSet<EdgeIndex> edges;
  IdSet<FaceIndex> faces;
  std::vector<Eigen::Vector3d> p_B;             // of vertices.ids[k]
  std::vector<Eigen::AlignedBox3d> edge_boxes;  // of edges.ids[k]
  std::vector<Eigen::AlignedBox3d> face_boxes;  // of faces.ids[k]
  std::vector<Eigen::Vector3d> n_B;             // of faces.ids[k]
  std::vector<double> offsets;                  // of faces.ids[k]

  const Eigen::Vector3d& Position(VertexIndex v) const { return p_B[vertices.Slot(v)]; }
};

// Finds every touching element pair of A and B at one pose that is not dominated by another
// touching pair. The triangle pairs of A and B within reach of each other (the parts'
// hierarchies) give the elements of each part that can touch the other; only those are placed and
// classified, so the cost follows the contact, not the parts' sizes.
//
// Pairs are visited by decreasing total dimension (f-f; e-f, f-e; v-f, f-v, e-e; v-e, e-v; v-v):
// a pair can only be dominated by a pair of higher total dimension, so a candidate already
// dominated by a pair found earlier is skipped without being classified.
class TouchFinder {
 public:
  explicit TouchFinder(const TouchContext& context)
      : context_(context), A_(context.A()), B_(context.B()),
        mesh_A_(context.pair().collision_data().moving),
        mesh_B_(context.pair().collision_data().fixed), tol_(context.tol()),
        reach_(kRelativeCandidateReach * context.tol()) {}

  std::vector<Contact> Find() {
    NearTriangles();
    if (scratch_.near.empty()) return {};
    Collect(true, scratch_.A);
    Collect(false, scratch_.B);
    const NearElements& A = scratch_.A;
    const NearElements& B = scratch_.B;
    FaceFace(A, B);
    ElementsOnFaces(ElementKind::kEdge, A, B, true);
    ElementsOnFaces(ElementKind::kEdge, B, A, false);
    ElementsOnFaces(ElementKind::kVertex, A, B, true);
    ElementsOnFaces(ElementKind::kVertex, B, A, false);
    EdgeEdge(A, B);
    VerticesOnEdges(A, B, true);
    VerticesOnEdges(B, A, false);
    VertexVertex(A, B);
    return std::move(touching_);
  }

 private:
  // The triangle pairs whose bounding volumes come within reach and which are not Separated, in
  // scratch_.near.
  void NearTriangles() {
    std::vector<IndexPair>& near = scratch_.near;
    near.clear();
    if (!BvhRootsWithin(mesh_A_, context_.X_BA(), mesh_B_, reach_)) return;
    const std::size_t nA = mesh_A_.triangles.size(), nB = mesh_B_.triangles.size();
    if (nA * nB > kMaxDirectTrianglePairs) {
      VisitNearTrianglePairs(mesh_A_, context_.X_BA(), mesh_B_, reach_, [&](int ta, int tb) {
        if (!Separated(ta, PlacedTriangle(ta), tb)) {
          near.emplace_back(ta, tb);
        }
        return false;
      });
      return;
    }
    // A's triangles placed, then B's triangles near A's box, then the pairs.
    std::vector<Triangle>& placed_A = scratch_.placed_A;
    std::vector<Eigen::AlignedBox3d>& boxes_A = scratch_.boxes_A;
    std::vector<int>& near_B = scratch_.near_B;
    placed_A.clear();
    boxes_A.clear();
    Eigen::AlignedBox3d box_A;
    for (std::size_t ta = 0; ta < nA; ++ta) {
      placed_A.push_back(PlacedTriangle(static_cast<int>(ta)));
      Eigen::AlignedBox3d box;
      for (const Eigen::Vector3d& p : placed_A.back()) box.extend(p);
      boxes_A.push_back(Grown(box, reach_));
      box_A.extend(boxes_A.back());
    }
    near_B.clear();
    for (std::size_t tb = 0; tb < nB; ++tb) {
      if (box_A.intersects(mesh_B_.part_boxes[tb])) near_B.push_back(static_cast<int>(tb));
    }
    for (std::size_t ta = 0; ta < nA; ++ta) {
      for (int tb : near_B) {
        if (boxes_A[ta].intersects(mesh_B_.part_boxes[tb]) &&
            !Separated(static_cast<int>(ta), placed_A[ta], tb)) {
          near.emplace_back(static_cast<int>(ta), tb);
        }
      }
    }
  }

  // Triangle ta of A, placed in B.
  Triangle PlacedTriangle(int ta) const {
    const std::array<VertexIndex, 3>& v = mesh_A_.triangles[ta];
    return {context_.p_BvA(v[0]), context_.p_BvA(v[1]), context_.p_BvA(v[2])};
  }

  // True when triangle ta of A (placed: p_B) lies wholly farther than the reach on one side of
  // the plane of tb's face, or tb of B of that of ta's face: then none of their elements touch.
  bool Separated(int ta, const Triangle& p_B, int tb) const {
    auto beyond = [this](const std::array<double, 3>& d) {
      return (d[0] > reach_ && d[1] > reach_ && d[2] > reach_) ||
             (d[0] < -reach_ && d[1] < -reach_ && d[2] < -reach_);
    };
    const Face& fb = B_.face(mesh_B_.triangle_face[tb]);
    std::array<double, 3> d;
    for (int k = 0; k < 3; ++k) d[k] = fb.n_P.dot(p_B[k]) - fb.offset;
    if (beyond(d)) return true;
    const int fa = mesh_A_.triangle_face[ta];
    const Eigen::Vector3d n = context_.n_BfA(fa);
    const double offset = context_.offset_BfA(fa);
    const std::array<VertexIndex, 3>& vb = mesh_B_.triangles[tb];
    for (int k = 0; k < 3; ++k) d[k] = n.dot(B_.vertex(vb[k]).p_P) - offset;
    return beyond(d);
  }

  // The elements of the near triangles of A (`of_A`) or B, placed.
  void Collect(bool of_A, NearElements& out) const {
    const TriangleMesh& mesh = of_A ? mesh_A_ : mesh_B_;
    const Polyhedron& P = of_A ? A_ : B_;
    out.vertices.Reset(P.num_vertices());
    out.edges.Reset(P.num_edges());
    out.faces.Reset(P.num_faces());
    for (const IndexPair& pair : scratch_.near) {
      const int t = of_A ? pair.first : pair.second;
      for (VertexIndex v : mesh.triangles[t]) out.vertices.Add(v);
      for (EdgeIndex e : mesh.triangle_edges[t]) {
        if (e.is_valid()) out.edges.Add(e);
      }
      out.faces.Add(mesh.triangle_face[t]);
    }
    out.p_B.clear();
    for (VertexIndex v : out.vertices.ids) {
      out.p_B.push_back(of_A ? context_.p_BvA(v) : P.vertex(v).p_P);
    }
    out.edge_boxes.clear();
    for (EdgeIndex e : out.edges.ids) {
      const Edge& edge = P.edge(e);
      const Eigen::Vector3d& p0 = out.Position(edge.v0);
      const Eigen::Vector3d& p1 = out.Position(edge.v1);
      const Eigen::AlignedBox3d box(p0.cwiseMin(p1), p0.cwiseMax(p1));
      out.edge_boxes.push_back(Grown(box, tol_));
    }
    out.face_boxes.clear();
    out.n_B.clear();
    out.offsets.clear();
    for (FaceIndex f : out.faces.ids) {
      const Face& face = P.face(f);
      const Eigen::AlignedBox3d& box_P = mesh.face_boxes[f];
      if (of_A) {  // the part-frame box, turned: a box around the turned one
        const Eigen::Matrix3d& R = context_.X_BA().linear();
        const Eigen::Vector3d center = context_.X_BA() * box_P.center();
        const Eigen::Vector3d half = R.cwiseAbs() * (0.5 * box_P.sizes());
        out.face_boxes.push_back(Grown(Eigen::AlignedBox3d(center - half, center + half), tol_));
        out.n_B.push_back(context_.n_BfA(f));
        out.offsets.push_back(context_.offset_BfA(f));
      } else {
        out.face_boxes.push_back(Grown(box_P, tol_));
        out.n_B.push_back(face.n_P);
        out.offsets.push_back(face.offset);
      }
    }
  }

  // Classifies a (of A) and b (of B) unless dominated by a pair found before.
  void Try(ElementRef a, ElementRef b) {
    for (const Contact& c : touching_) {
      if (InClosure(A_, a, c.a) && InClosure(B_, b, c.b)) return;
    }
    if (const std::optional<ContactType> type = context_.Classify(a, b, nullptr)) {
      touching_.push_back(Contact{a, b, *type});
    }
  }
  // Try with the elements in the order of their parts: u of the part `first_is_A` says.
  void TryOrdered(ElementRef u, ElementRef v, bool first_is_A) {
    if (first_is_A) {
      Try(u, v);
    } else {
      Try(v, u);
    }
  }

  // f-f: near-antiparallel faces whose boxes meet. A face contact needs an overlap of area above
  // tol × scale, so of diameter D above sqrt(tol scale), within tol of the plane: tilted by at
  // most 2 tol / D = 2 sqrt(tol / scale) (twice that here).
  void FaceFace(const NearElements& A, const NearElements& B) {
    const double max_tilt = 4.0 * std::sqrt(tol_ / context_.pair().tolerances().scale);
    const double antiparallel = -(1.0 - 0.5 * max_tilt * max_tilt);
    for (std::size_t i = 0; i < A.faces.ids.size(); ++i) {
      for (std::size_t j = 0; j < B.faces.ids.size(); ++j) {
        if (A.n_B[i].dot(B.n_B[j]) > antiparallel || !A.face_boxes[i].intersects(B.face_boxes[j])) {
          continue;
        }
        Try(ElementRef::Face(A.faces.ids[i]), ElementRef::Face(B.faces.ids[j]));
      }
    }
  }

  // e-f and v-f (from = A, first_is_A) or f-e and f-v (from = B): elements of `from` of `kind`
  // within tol of the plane of a face of `onto` (an edge: its ends not both beyond tol on one
  // side), their boxes meeting.
  void ElementsOnFaces(ElementKind kind, const NearElements& from, const NearElements& onto,
                       bool first_is_A) {
    const Polyhedron& P = first_is_A ? A_ : B_;
    for (std::size_t j = 0; j < onto.faces.ids.size(); ++j) {
      const ElementRef face = ElementRef::Face(onto.faces.ids[j]);
      auto distance = [&](VertexIndex v) {
        return onto.n_B[j].dot(from.Position(v)) - onto.offsets[j];
      };
      if (kind == ElementKind::kVertex) {
        for (std::size_t i = 0; i < from.vertices.ids.size(); ++i) {
          if (std::abs(distance(from.vertices.ids[i])) > tol_ ||
              !onto.face_boxes[j].contains(from.p_B[i])) {
            continue;
          }
          TryOrdered(ElementRef::Vertex(from.vertices.ids[i]), face, first_is_A);
        }
        continue;
      }
      for (std::size_t i = 0; i < from.edges.ids.size(); ++i) {
        const Edge& e = P.edge(from.edges.ids[i]);
        const double d0 = distance(e.v0), d1 = distance(e.v1);
        if ((d0 > tol_ && d1 > tol_) || (d0 < -tol_ && d1 < -tol_) ||
            !from.edge_boxes[i].intersects(onto.face_boxes[j])) {
          continue;
        }
        TryOrdered(ElementRef::Edge(from.edges.ids[i]), face, first_is_A);
      }
    }
  }

  // e-e: edges whose boxes meet.
  void EdgeEdge(const NearElements& A, const NearElements& B) {
    for (std::size_t i = 0; i < A.edges.ids.size(); ++i) {
      for (std::size_t j = 0; j < B.edges.ids.size(); ++j) {
        if (A.edge_boxes[i].intersects(B.edge_boxes[j])) {
          Try(ElementRef::Edge(A.edges.ids[i]), ElementRef::Edge(B.edges.ids[j]));
        }
      }
    }
  }

  // v-e (from = A, first_is_A) or e-v (from = B): vertices inside an edge's box.
  void VerticesOnEdges(const NearElements& from, const NearElements& onto, bool first_is_A) {
    for (std::size_t i = 0; i < from.vertices.ids.size(); ++i) {
      for (std::size_t j = 0; j < onto.edges.ids.size(); ++j) {
        if (onto.edge_boxes[j].contains(from.p_B[i])) {
          TryOrdered(ElementRef::Vertex(from.vertices.ids[i]), ElementRef::Edge(onto.edges.ids[j]),
                     first_is_A);
        }
      }
    }
  }

  void VertexVertex(const NearElements& A, const NearElements& B) {
    for (std::size_t i = 0; i < A.vertices.ids.size(); ++i) {
      for (std::size_t j = 0; j < B.vertices.ids.size(); ++j) {
        if ((A.p_B[i] - B.p_B[j]).squaredNorm() <= 4.0 * tol_ * tol_) {
          Try(ElementRef::Vertex(A.vertices.ids[i]), ElementRef::Vertex(B.vertices.ids[j]));
        }
      }
    }
  }

  // Buffers reused across queries on a thread (identification runs once per candidate
  // configuration in the samplers' inner loops).
  struct Scratch {
    std::vector<IndexPair> near;
    std::vector<Triangle> placed_A;
    std::vector<Eigen::AlignedBox3d> boxes_A;
    std::vector<int> near_B;
    NearElements A, B;
  };
  static thread_local Scratch scratch_;

  const TouchContext& context_;
  const Polyhedron& A_;
  const Polyhedron& B_;
  const TriangleMesh& mesh_A_;
  const TriangleMesh& mesh_B_;
  double tol_;
  double reach_;
  std::vector<Contact> touching_;
};

thread_local TouchFinder::Scratch TouchFinder::scratch_;

// Every touching element pair of any type that is not dominated by another touching pair.
std::vector<Contact> TouchingPairs(const TouchContext& context) {
  return TouchFinder(context).Find();
}

}  // namespace

Identification Identify(const ContactPair& pair, const Eigen::Isometry3d& X_BA) {
  const TouchContext context(pair, X_BA);
  const std::vector<Contact> touching = TouchingPairs(context);
  std::vector<PrincipalContact> principal;
  Identification result;
  for (const Contact& c : touching) {
    if (IsPrincipalType(c.type)) {
      principal.push_back(PrincipalContact{c.a, c.b});
    } else {
      result.degenerate.push_back(c);
    }
  }
  result.cf = ContactFormation(std::move(principal));
  std::sort(result.degenerate.begin(), result.degenerate.end());
  if (Logger().should_log(spdlog::level::trace)) {
    Logger().trace("Identify: {} touching pairs, CF '{}', {} degenerate", touching.size(),
                   result.cf.ToString(), result.degenerate.size());
  }
  return result;
}

bool PrincipalContactHolds(const ContactPair& pair, const PrincipalContact& pc,
                           const Eigen::Isometry3d& X_BA) {
  const ContactType type = pc.type();  // throws for degenerate pairs of kinds
  const TouchContext context(pair, X_BA);
  context.CheckElement(pc.a, true);
  context.CheckElement(pc.b, false);
  const std::optional<ContactType> found = context.Classify(pc.a, pc.b, nullptr);
  if (!found || *found != type) return false;
  // Only pairs of cofaces of uA and uB can dominate pc.
  for (ElementRef a : Cofaces(context.A(), pc.a)) {
    for (ElementRef b : Cofaces(context.B(), pc.b)) {
      if (a == pc.a && b == pc.b) continue;
      if (context.Classify(a, b, nullptr)) return false;
    }
  }
  return true;
}

}  // namespace cfplan
