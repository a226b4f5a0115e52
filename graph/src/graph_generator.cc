// GenerateContactStateGraph: divide and merge, layer by layer, with the candidates of a layer
// realised in parallel and merged in a fixed order (DESIGN.md, "Contact-state graph").

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "cfplan/core/contact_geometry.h"
#include "cfplan/core/error.h"
#include "cfplan/core/logging.h"
#include "cfplan/core/parallel_for.h"
#include "cfplan/core/pose.h"
#include "cfplan/core/projection.h"
#include "cfplan/core/validity.h"
#include "cfplan/graph/contact_state_graph.h"
#include "cfplan/sampling/contact_sampler.h"
#include "tightening.h"

namespace cfplan {
namespace {

using Clock = std::chrono::steady_clock;
using graph_internal::TighteningStep;

// Guarded translations tried to move a seed into the region of interest.
constexpr int kRegionPulls = 3;

// Random streams: a 64-bit seed per task from the generator's draw and the task's CFs, by
// FNV-1a of the canonical text and SplitMix64 (fixed functions: the same on every platform).
std::uint64_t Fnv1a(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  return h;
}

std::uint64_t StreamSeed(std::uint64_t master, const ContactFormation& a,
                         const ContactFormation* b = nullptr) {
  std::uint64_t h = SplitMix64(master ^ Fnv1a(a.ToString()));
  if (b) h = SplitMix64(h ^ Fnv1a("|" + b->ToString()));
  return h;
}

StepKind StepOf(RelaxationKind kind) {
  return kind == RelaxationKind::kDropPc ? StepKind::kDrop : StepKind::kReplace;
}

std::string RoleName(unsigned roles) {
  if (roles & kGoalRoot) return "goal";
  if (roles & kStartRoot) return "start";
  if (roles & kScenarioRoot) return "scenario root";
  return "root";
}

// One CF of a layer: its configurations, candidates and tightenings (phase A).
struct Expansion {
  CfId node{0};
  std::vector<Eigen::Isometry3d> starts;
  std::vector<int> candidates;             // indices into the layer's candidates
  std::vector<UnseededCandidate> outside;  // candidates out of the region's reach
  std::vector<TighteningStep> tightenings;
  std::vector<double> tightening_margins;
  GraphCounters counters;
  bool ran = false;
};

// One relaxation candidate of a layer and how it was realised (phase B).
struct Candidate {
  int expansion = 0;
  Relaxation relaxation;
  bool known = false;  // its CF was a node when the layer started
  std::optional<Eigen::Isometry3d> seed;
  double margin = 0.0;
  UnseededReason reason = UnseededReason::kBudgetSpent;
  std::string detail;
  bool constructed = false;
  bool ran = false;
};

class Generator {
 public:
  Generator(const ContactPair& pair, const GraphOptions& options, std::uint64_t master)
      : pair_(pair), options_(options), motions_(pair), master_(master),
        threads_(ThreadCount(options.threads)), start_(Clock::now()) {}

  GraphResult Run(const std::vector<GraphRoot>& roots) {
    std::vector<CfId> layer = AddRoots(roots);
    for (int depth = 0; !layer.empty(); ++depth) {
      if (options_.max_depth >= 0 && depth >= options_.max_depth) {
        Cut(GraphBound::kMaxDepth);
        break;
      }
      if (Expired()) {
        Cut(GraphBound::kTimeLimit);
        break;
      }
      layer = ExpandLayer(layer, depth);
    }
    // A candidate that another step joined after all (a tightening from the candidate's CF
    // back to its parent, in the same or a later layer) was not left without a seed.
    std::vector<UnseededCandidate>& u = result_.unseeded_candidates;
    u.erase(std::remove_if(u.begin(), u.end(),
                           [&](const UnseededCandidate& c) {
                             const std::optional<CfId> node = result_.graph.Find(c.cf);
                             return node && result_.graph.Joined(c.parent, *node);
                           }),
            u.end());
    result_.unseeded = static_cast<int>(u.size());
    Logger().debug(
        "contact-state graph: {} CFs, {} edges, {} candidates, {} without a seed, cut by {}",
        result_.graph.num_nodes(), result_.graph.num_edges(), result_.candidates, result_.unseeded,
        GraphBoundName(result_.cut_by));
    return std::move(result_);
  }

 private:
  bool Expired() const {
    return options_.time_limit_seconds > 0.0 &&
           std::chrono::duration<double>(Clock::now() - start_).count() >
               options_.time_limit_seconds;
  }

  void Cut(GraphBound bound) {
    if (!result_.truncated) result_.cut_by = bound;
    result_.truncated = true;
  }

  double MinMargin() const { return options_.min_margin_tolerances * pair_.tolerances().length; }

  // X (a valid configuration of cf) moved into the region along the CF's free translations,
  // toward the region's centre, guarded by the event search; none when that fails.
  std::optional<Eigen::Isometry3d> IntoRegion(const ContactFormation& cf,
                                              const Eigen::Isometry3d& X) const {
    const RegionOfInterest& region = options_.region;
    if (region.Contains(X)) return X;
    const double tol = pair_.tolerances().length;
    Eigen::Isometry3d Y = X;
    for (int i = 0; i < kRegionPulls; ++i) {
      Eigen::Vector3d target = region.box ? region.box->center() : region.centres.front();
      if (!region.box) {
        for (const Eigen::Vector3d& c : region.centres) {
          if ((c - Y.translation()).norm() < (target - Y.translation()).norm()) target = c;
        }
      }
      const Eigen::Vector3d d = target - Y.translation();
      Eigen::Vector3d v = Eigen::Vector3d::Zero();
      for (const Eigen::Vector3d& b : FreeTranslationDirections(pair_, cf, Y)) v += d.dot(b) * b;
      const double length = v.norm();
      if (length <= tol) return std::nullopt;
      const RigidMotion motion = RigidMotion::Translation(v);
      const double hi = motions_.FreeRange(cf, Y, motion, length, /*pass_convex_rims=*/true).hi;
      const double amount = hi >= length ? length : 0.5 * hi;
      if (amount <= tol) return std::nullopt;
      const std::optional<Eigen::Isometry3d> P =
          ProjectOntoContactFormation(pair_, cf, motion.Apply(Y, amount));
      if (!P || !IsValidConfiguration(pair_, cf, *P, true)) return std::nullopt;
      Y = *P;
      if (region.Contains(Y)) return Y;
    }
    return std::nullopt;
  }

  // What became of a configuration offered as a seed.
  enum class Offer { kKept, kOutside, kNoMargin };

  // The seed of a new CF from X (a valid configuration of it): moved into the region, pushed
  // inside the CF (WidenSeedMargin), kept when it keeps the minimum margin.
  Offer NewSeed(const ContactFormation& cf, const Eigen::Isometry3d& X, RandomGenerator& rng,
                Eigen::Isometry3d* seed, double* margin) const {
    const std::optional<Eigen::Isometry3d> inside = IntoRegion(cf, X);
    if (!inside) return Offer::kOutside;
    const WidenedSeed w = WidenSeedMargin(motions_, cf, *inside, rng, options_.margin);
    if (options_.region.Contains(w.X_BA)) {
      *seed = w.X_BA;
      *margin = w.clearance.distance;
    } else {
      *seed = *inside;
      *margin = motions_.NearestOtherContact(cf, *inside).distance;
    }
    const bool inside_cf = *margin >= MinMargin() && RegionExtent(cf, *seed) >= MinMargin();
    return inside_cf ? Offer::kKept : Offer::kNoMargin;
  }

  // The smallest extent of the regions of cf's line and plane PCs at X [model units]: a contact
  // segment's length, an overlap polygon's width (its smallest extent across one of its edges);
  // +infinity with point PCs only. A region thinner than the margin puts the seed on the CF's
  // boundary: shrinking it to nothing lowers the PC (an f-f sliver on a hole's wall becomes f-e on
  // the rim), a change of CF that NearestOtherContact does not see (the rim is in the PC's
  // closure).
  double RegionExtent(const ContactFormation& cf, const Eigen::Isometry3d& X) const {
    double extent = std::numeric_limits<double>::infinity();
    for (const PrincipalContact& pc : cf.pcs()) {
      if (pc.contact_class() == ContactClass::kPoint) continue;
      const std::optional<ContactRegion> region = TouchingRegion(pair_, pc, X);
      if (!region || region->points_B.size() < 2) return 0.0;
      const std::vector<Eigen::Vector3d>& p = region->points_B;
      if (pc.contact_class() == ContactClass::kLine) {
        extent = std::min(extent, (p.back() - p.front()).norm());
        continue;
      }
      double width = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < p.size(); ++i) {
        const Eigen::Vector3d u = region->n_B.cross(p[(i + 1) % p.size()] - p[i]);
        if (u.norm() <= pair_.tolerances().length) continue;
        double lo = 0.0, hi = 0.0;
        for (const Eigen::Vector3d& q : p) {
          const double d = u.normalized().dot(q - p[i]);
          lo = std::min(lo, d);
          hi = std::max(hi, d);
        }
        width = std::min(width, hi - lo);
      }
      extent = std::min(extent, std::isfinite(width) ? width : 0.0);
    }
    return extent;
  }

  // False when some PC of `cf` cannot touch with A's origin in the region.
  bool RegionReaches(const ContactFormation& cf) const {
    if (options_.region.unbounded()) return true;
    for (const PrincipalContact& pc : cf.pcs()) {
      double reach = 0.0;
      for (const Eigen::Vector3d& p : ElementPoints(pair_.moving(), pc.a))
        reach = std::max(reach, p.norm());
      Eigen::AlignedBox3d box;
      for (const Eigen::Vector3d& p : ElementPoints(pair_.fixed(), pc.b)) box.extend(p);
      if (!options_.region.Reaches(box, reach + pair_.tolerances().length)) return false;
    }
    return true;
  }

  static std::vector<Eigen::Vector3d> ElementPoints(const Polyhedron& P, const ElementRef& e) {
    std::vector<Eigen::Vector3d> out;
    switch (e.kind) {
      case ElementKind::kVertex: out.push_back(P.vertex(e.vertex()).p_P); break;
      case ElementKind::kEdge: {
        const Edge& edge = P.edge(e.edge());
        out = {P.vertex(edge.v0).p_P, P.vertex(edge.v1).p_P};
        break;
      }
      case ElementKind::kFace:
        for (const auto& loop : P.face(e.face()).loops)
          for (VertexIndex v : loop) out.push_back(P.vertex(v).p_P);
        break;
    }
    return out;
  }

  std::vector<CfId> AddRoots(const std::vector<GraphRoot>& roots) {
    std::vector<CfId> layer;
    for (const GraphRoot& root : roots) {
      CFPLAN_THROW_UNLESS(!root.cf.empty(), "a ", RoleName(root.roles),
                          " CF must have at least one PC");
      const ValidityReport report = CheckConfiguration(pair_, root.cf, root.seed_X_BA, true);
      CFPLAN_THROW_UNLESS(report.valid, RoleName(root.roles), " seed does not satisfy CF '",
                          root.cf.ToString(), "' at ", PoseToText(root.seed_X_BA), ": identified '",
                          report.identified.cf.ToString(), "'",
                          report.globally_valid || !report.locally_valid ? "" : ", overlap");
      if (const std::optional<CfId> known = result_.graph.Find(root.cf)) {
        result_.graph.AddRoles(*known, root.roles);
        continue;
      }
      if (result_.graph.num_nodes() >= options_.max_nodes) {
        Cut(GraphBound::kMaxNodes);
        continue;
      }
      Eigen::Isometry3d seed = root.seed_X_BA;
      double margin = motions_.NearestOtherContact(root.cf, seed).distance;
      if (root.widen) {
        // Roots reached by guarded motions sit at a contact event: push them inside their CF.
        RandomGenerator rng(StreamSeed(master_, root.cf));
        const WidenedSeed w = WidenSeedMargin(motions_, root.cf, seed, rng, options_.margin);
        seed = w.X_BA;
        margin = w.clearance.distance;
      }
      CfNode node{root.cf, ComputeDof(pair_, root.cf, seed), seed, false, 0, 0, margin};
      const CfId id = result_.graph.AddNode(node);
      result_.graph.AddRoles(id, root.roles);
      layer.push_back(id);
    }
    return layer;
  }

  // Phase A for one CF: starts, candidates (filtered by the graph as the layer began) and the
  // tightenings with their seeds.
  void Expand(Expansion& e, std::vector<Candidate>* candidates_out) {
    if (Expired()) return;
    const CfNode& node = result_.graph.nodes()[e.node];
    RandomGenerator rng(StreamSeed(master_, node.cf));
    e.starts = {node.seed_X_BA};
    if (options_.parent_samples > 0) {
      SampleOptions request;
      request.cf = node.cf;
      request.seed_X_BA = node.seed_X_BA;
      request.count = options_.parent_samples;
      request.globally_valid = true;
      // A few starts are enough: a CF whose samples are hard to draw gets fewer of them.
      request.max_tries_per_sample = options_.parent_sample_tries;
      request.method = SampleMethod::kProjection;
      for (const Eigen::Isometry3d& X : SampleContacts(pair_, request, rng).samples) {
        if (options_.region.Contains(X)) e.starts.push_back(X);
      }
    }
    for (const Relaxation& r : LessConstrainedNeighbours(pair_.moving(), pair_.fixed(), node.cf)) {
      const std::optional<CfId> known = result_.graph.Find(r.cf);
      if (known && result_.graph.Joined(e.node, *known)) continue;
      if (!RegionReaches(r.cf)) {
        e.outside.push_back({e.node, r.cf, StepOf(r.kind), UnseededReason::kOutsideRegion,
                             "its PCs cannot touch with A's origin in the region"});
        continue;
      }
      Candidate c;
      c.relaxation = r;
      c.known = known.has_value();
      candidates_out->push_back(std::move(c));
    }
    graph_internal::TighteningOptions tightening;
    tightening.max_events = options_.tighten_events;
    tightening.max_distance =
        options_.tighten_distance * (pair_.moving().diagonal() + pair_.fixed().diagonal());
    const std::vector<Eigen::Isometry3d> from(
        e.starts.begin(),
        e.starts.begin() + std::min<std::size_t>(e.starts.size(), options_.tighten_starts));
    for (TighteningStep& step :
         graph_internal::Tighten(motions_, node.cf, from, tightening, &e.counters)) {
      const std::optional<CfId> known = result_.graph.Find(step.cf);
      if (known && result_.graph.Joined(e.node, *known)) continue;
      double margin = 0.0;
      if (known) {
        if (!IntoRegion(step.cf, step.X_BA)) continue;
      } else if (NewSeed(step.cf, step.X_BA, rng, &step.X_BA, &margin) != Offer::kKept) {
        ++e.counters.tighten_no_margin;
        continue;
      }
      e.tightenings.push_back(std::move(step));
      e.tightening_margins.push_back(margin);
    }
    e.ran = true;
  }

  // Offers X as the candidate's seed; true when kept. Counts what became of the others.
  bool Offered(Candidate& c, const Eigen::Isometry3d& X, RandomGenerator& rng, bool* outside,
               bool* no_margin) const {
    if (c.known) {
      // Only the edge is needed: a configuration in the region witnesses it.
      const std::optional<Eigen::Isometry3d> inside = IntoRegion(c.relaxation.cf, X);
      if (inside) c.seed = inside;
      *outside = *outside || !inside;
      return c.seed.has_value();
    }
    Eigen::Isometry3d seed;
    const Offer offer = NewSeed(c.relaxation.cf, X, rng, &seed, &c.margin);
    if (offer == Offer::kKept) c.seed = seed;
    *outside = *outside || offer == Offer::kOutside;
    *no_margin = *no_margin || offer == Offer::kNoMargin;
    return c.seed.has_value();
  }

  // Phase B for one candidate: construction from each start, then the random search.
  void Realise(Candidate& c, const Expansion& e) {
    if (Expired()) return;
    const CfNode& node = result_.graph.nodes()[e.node];
    const ContactFormation& target = c.relaxation.cf;
    RandomGenerator rng(StreamSeed(master_, node.cf, &target));
    bool only_impossible = true, only_apart = true, outside = false, no_margin = false;
    const std::size_t tries = std::min<std::size_t>(e.starts.size(), options_.construct_starts);
    for (std::size_t i = 0; i < tries && !c.seed; ++i) {
      const ConstructedSeed built =
          ConstructNeighbourSeed(motions_, node.cf, e.starts[i], target, options_.construction);
      if (i == 0)
        c.detail = std::string(ConstructionOutcomeName(built.outcome)) + ": " + built.detail;
      only_impossible = only_impossible && (built.outcome == ConstructionOutcome::kBlocked ||
                                            built.outcome == ConstructionOutcome::kNoMotion ||
                                            built.outcome == ConstructionOutcome::kApart);
      only_apart = only_apart && built.outcome == ConstructionOutcome::kApart;
      if (built.seed) c.constructed = Offered(c, *built.seed, rng, &outside, &no_margin);
    }
    // Elements apart that no slide keeping the parent brings together: small random motions do
    // not bring them together either (measured: 4 of 2991 on the AGH peg), so no search.
    if (!c.seed && !only_apart) {
      SeedSearchOptions search = options_.seed_search;
      search.parent_samples = 0;
      const SeedSearchResult found = FindSeedNear(pair_, e.starts, target, rng, search);
      if (found.seed && Offered(c, *found.seed, rng, &outside, &no_margin)) {
        Logger().debug("graph: '{}' -> '{}' seeded by the random search ({})", node.cf.ToString(),
                       target.ToString(), c.detail);
      }
    }
    if (!c.seed) {
      c.reason = no_margin         ? UnseededReason::kNoMargin
                 : outside         ? UnseededReason::kOutsideRegion
                 : only_impossible ? UnseededReason::kImpossibleByConstruction
                                   : UnseededReason::kBudgetSpent;
    }
    c.ran = true;
  }

  // A node for `cf` (existing, or new at `depth` when there is room); an invalid id when cut.
  CfId Join(const ContactFormation& cf, const Eigen::Isometry3d& seed, double margin, int depth,
            std::vector<CfId>* next) {
    if (const std::optional<CfId> known = result_.graph.Find(cf)) return *known;
    if (result_.graph.num_nodes() >= options_.max_nodes) {
      Cut(GraphBound::kMaxNodes);
      return CfId();
    }
    const CfId id = result_.graph.AddNode(
        {cf, ComputeDof(pair_, cf, seed), seed, false, kNotARoot, depth, margin});
    next->push_back(id);
    return id;
  }

  static void Add(GraphCounters* total, const GraphCounters& part) {
    total->guarded_motions += part.guarded_motions;
    total->tighten_steps += part.tighten_steps;
    total->tighten_not_one_step += part.tighten_not_one_step;
    total->tighten_no_margin += part.tighten_no_margin;
  }

  void Merge(const Expansion& e, const std::vector<Candidate>& candidates, int depth,
             std::vector<CfId>* next) {
    Add(&result_.counters, e.counters);
    for (const UnseededCandidate& u : e.outside) {
      ++result_.candidates;
      result_.unseeded_candidates.push_back(u);
    }
    for (int i : e.candidates) {
      const Candidate& c = candidates[i];
      const Relaxation& r = c.relaxation;
      ++result_.candidates;
      if (!c.seed) {
        result_.unseeded_candidates.push_back({e.node, r.cf, StepOf(r.kind), c.reason, c.detail});
        continue;
      }
      (c.constructed ? result_.counters.constructed : result_.counters.searched) += 1;
      const CfId child = Join(r.cf, *c.seed, c.margin, depth + 1, next);
      if (child.is_valid()) result_.graph.AddEdge({e.node, child, StepOf(r.kind), r.from, r.to});
    }
    for (std::size_t i = 0; i < e.tightenings.size(); ++i) {
      const TighteningStep& t = e.tightenings[i];
      const CfId parent = Join(t.cf, t.X_BA, e.tightening_margins[i], depth + 1, next);
      if (parent.is_valid()) result_.graph.AddEdge({parent, e.node, t.kind, t.from, t.to});
    }
  }

  std::vector<CfId> ExpandLayer(const std::vector<CfId>& layer, int depth) {
    std::vector<Expansion> expansions(layer.size());
    std::vector<std::vector<Candidate>> per_node(layer.size());
    for (std::size_t i = 0; i < layer.size(); ++i) expansions[i].node = layer[i];
    const Clock::time_point t0 = Clock::now();
    ParallelFor(static_cast<int>(layer.size()), threads_,
                [&](int i, int) { Expand(expansions[i], &per_node[i]); });
    const Clock::time_point t1 = Clock::now();
    std::vector<Candidate> candidates;
    for (std::size_t i = 0; i < layer.size(); ++i) {
      for (Candidate& c : per_node[i]) {
        c.expansion = static_cast<int>(i);
        expansions[i].candidates.push_back(static_cast<int>(candidates.size()));
        candidates.push_back(std::move(c));
      }
    }
    ParallelFor(static_cast<int>(candidates.size()), threads_,
                [&](int i, int) { Realise(candidates[i], expansions[candidates[i].expansion]); });
    const Clock::time_point t2 = Clock::now();
    std::vector<CfId> next;
    for (const Expansion& e : expansions) {
      const bool complete = e.ran && std::all_of(e.candidates.begin(), e.candidates.end(),
                                                 [&](int i) { return candidates[i].ran; });
      if (!complete) {
        Cut(GraphBound::kTimeLimit);
        return {};
      }
      Merge(e, candidates, depth, &next);
      ++examined_;
      if (options_.on_progress) options_.on_progress(examined_, result_.graph.num_nodes());
    }
    auto seconds = [](Clock::time_point a, Clock::time_point b) {
      return std::chrono::duration<double>(b - a).count();
    };
    Logger().debug(
        "graph layer {}: {} CFs expanded in {:.3f} s, {} candidates realised in {:.3f} s, "
        "merged in {:.3f} s ({} threads)",
        depth, layer.size(), seconds(t0, t1), candidates.size(), seconds(t1, t2),
        seconds(t2, Clock::now()), threads_);
    return next;
  }

  const ContactPair& pair_;
  const GraphOptions& options_;
  const GuardedMotions motions_;
  const std::uint64_t master_;
  const int threads_;
  const Clock::time_point start_;
  GraphResult result_;
  int examined_ = 0;
};

void CheckOptions(const GraphOptions& o) {
  CFPLAN_THROW_UNLESS(o.max_nodes >= 1, "max_nodes ", o.max_nodes, " must be >= 1");
  CFPLAN_THROW_UNLESS(o.max_depth >= -1, "max_depth ", o.max_depth, " must be >= -1");
  CFPLAN_THROW_UNLESS(o.time_limit_seconds >= 0.0, "time limit ", o.time_limit_seconds,
                      " must be >= 0");
  CFPLAN_THROW_UNLESS(o.threads >= 0, "threads ", o.threads, " must be >= 0");
  CFPLAN_THROW_UNLESS(o.parent_samples >= 0, "parent_samples ", o.parent_samples, " must be >= 0");
  CFPLAN_THROW_UNLESS(o.parent_sample_tries >= 1, "parent_sample_tries ", o.parent_sample_tries,
                      " must be >= 1");
  CFPLAN_THROW_UNLESS(o.tighten_starts >= 1, "tighten_starts ", o.tighten_starts, " must be >= 1");
  CFPLAN_THROW_UNLESS(o.construct_starts >= 1, "construct_starts ", o.construct_starts,
                      " must be >= 1");
  CFPLAN_THROW_UNLESS(o.tighten_events >= 1, "tighten_events ", o.tighten_events, " must be >= 1");
  CFPLAN_THROW_UNLESS(o.tighten_distance > 0.0, "tighten_distance ", o.tighten_distance,
                      " must be positive");
  CFPLAN_THROW_UNLESS(o.region.distance >= 0.0, "region distance ", o.region.distance,
                      " must be >= 0");
  CFPLAN_THROW_UNLESS(!(o.region.distance > 0.0) || !o.region.centres.empty(),
                      "a region distance needs centres (the start and goal positions)");
  CFPLAN_THROW_UNLESS(!o.region.box || !o.region.box->isEmpty(), "the region box is empty");
}

}  // namespace

GraphResult GenerateContactStateGraph(const ContactPair& pair, const std::vector<GraphRoot>& roots,
                                      RandomGenerator& rng, const GraphOptions& options) {
  CheckOptions(options);
  Generator generator(pair, options, rng());
  return generator.Run(roots);
}

GraphResult GenerateContactStateGraph(const ContactPair& pair, const std::vector<GoalCf>& goals,
                                      RandomGenerator& rng, const GraphOptions& options) {
  std::vector<GraphRoot> roots;
  for (const GoalCf& g : goals) roots.push_back({g.cf, g.seed_X_BA, kGoalRoot, false});
  return GenerateContactStateGraph(pair, roots, rng, options);
}

}  // namespace cfplan
