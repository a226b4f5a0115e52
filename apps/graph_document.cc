#include "graph_document.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "cfplan/core/error.h"
#include "cfplan/core/pose.h"
#include "cli_common.h"

namespace cfplan::app {
namespace {

using json = nlohmann::json;

json Margin(double margin) { return std::isfinite(margin) ? json(margin) : json(nullptr); }

// A document being read: values looked up by key, with errors naming the file and the key.
class Reader {
 public:
  explicit Reader(std::string path) : path_(std::move(path)) {
    std::ifstream in(path_, std::ios::binary);
    CFPLAN_THROW_UNLESS(in.good(), path_, ": cannot open the file");
    std::ostringstream text;
    text << in.rdbuf();
    try {
      root_ = json::parse(text.str());
    } catch (const json::parse_error& e) {
      throw InputError(internal::StrCat(path_, ": not valid JSON: ", e.what()));
    }
    CFPLAN_THROW_UNLESS(root_.is_object(), path_, ": the document is not a JSON object");
  }
  const json& root() const { return root_; }
  const json& At(const json& v, const std::string& key, const std::string& where) const {
    CFPLAN_THROW_UNLESS(v.is_object() && v.contains(key), path_, ": ", where, key, ": missing key");
    return v.at(key);
  }
  const json& Array(const json& v, const std::string& key, const std::string& where) const {
    const json& a = At(v, key, where);
    CFPLAN_THROW_UNLESS(a.is_array(), path_, ": ", where, key, ": expected an array");
    return a;
  }
  int Integer(const json& v, const std::string& key, const std::string& where, int lo,
              int hi) const {
    const json& x = At(v, key, where);
    CFPLAN_THROW_UNLESS(
        x.is_number_integer() && x.get<long long>() >= lo && x.get<long long>() < hi, path_, ": ",
        where, key, ": expected an integer in [", lo, ", ", hi, ")");
    return x.get<int>();
  }
  std::string String(const json& v, const std::string& key, const std::string& where) const {
    const json& x = At(v, key, where);
    CFPLAN_THROW_UNLESS(x.is_string(), path_, ": ", where, key, ": expected a string");
    return x.get<std::string>();
  }
  ContactFormation Cf(const json& v, const std::string& key, const std::string& where) const {
    try {
      return ContactFormation::Parse(String(v, key, where));
    } catch (const InputError& e) {
      throw InputError(internal::StrCat(path_, ": ", where, key, ": ", e.what()));
    }
  }
  Eigen::Isometry3d Pose(const json& v, const std::string& key, const std::string& where) const {
    const json& x = At(v, key, where);
    PoseArray values{};
    CFPLAN_THROW_UNLESS(x.is_array() && x.size() == 7, path_, ": ", where, key,
                        ": expected 7 numbers");
    for (std::size_t i = 0; i < 7; ++i) {
      CFPLAN_THROW_UNLESS(x[i].is_number(), path_, ": ", where, key, "[", i, "]: not a number");
      values[i] = x[i].get<double>();
    }
    return PoseFromArray(values, path_ + ": " + where + key);
  }
  template <typename Enum, std::size_t N>
  Enum Named(const json& v, const std::string& key, const std::string& where,
             const std::array<Enum, N>& values, const char* (*name)(Enum)) const {
    const std::string text = String(v, key, where);
    for (Enum e : values) {
      if (text == name(e)) return e;
    }
    throw InputError(internal::StrCat(path_, ": ", where, key, ": unknown value '", text, "'"));
  }

 private:
  std::string path_;
  json root_;
};

std::string Indexed(const char* name, std::size_t i) {
  return internal::StrCat(name, "[", i, "].");
}

void ReadNodes(const Reader& r, GraphResult* result) {
  const json& nodes = r.Array(r.root(), "nodes", "");
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const std::string where = Indexed("nodes", i);
    CfNode n;
    n.cf = r.Cf(nodes[i], "cf", where);
    n.seed_X_BA = r.Pose(nodes[i], "seed", where);
    const json& dof = r.At(nodes[i], "dof", where);
    n.dof.total = r.Integer(dof, "total", where + "dof.", 0, 7);
    n.dof.translational = r.Integer(dof, "t", where + "dof.", 0, 4);
    n.dof.rotational = r.Integer(dof, "r", where + "dof.", 0, 4);
    n.depth = r.Integer(nodes[i], "depth", where, 0, std::numeric_limits<int>::max());
    const json& margin = r.At(nodes[i], "margin", where);
    CFPLAN_THROW_UNLESS(margin.is_null() || margin.is_number(), "nodes[", i,
                        "].margin: expected a number or null");
    n.margin = margin.is_null() ? std::numeric_limits<double>::infinity() : margin.get<double>();
    CFPLAN_THROW_UNLESS(!result->graph.Find(n.cf), "nodes[", i, "].cf: repeated CF '",
                        n.cf.ToString(), "'");
    result->graph.AddNode(n);
  }
}

void ReadEdges(const Reader& r, GraphResult* result) {
  const json& edges = r.Array(r.root(), "edges", "");
  const int n = result->graph.num_nodes();
  const std::array<StepKind, 4> kinds = {StepKind::kDrop, StepKind::kReplace, StepKind::kAdd,
                                         StepKind::kRaise};
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const std::string where = Indexed("edges", i);
    CfEdge e;
    e.parent = CfId(r.Integer(edges[i], "parent", where, 0, n));
    e.child = CfId(r.Integer(edges[i], "child", where, 0, n));
    e.kind = r.Named(edges[i], "kind", where, kinds, StepKindName);
    CFPLAN_THROW_UNLESS(e.parent != e.child && result->graph.AddEdge(e), where,
                        " joins a node to itself or repeats an edge");
  }
  const std::array<UnseededReason, 4> reasons = {
      UnseededReason::kOutsideRegion, UnseededReason::kImpossibleByConstruction,
      UnseededReason::kBudgetSpent, UnseededReason::kNoMargin};
  const json& unseeded = r.Array(r.root(), "unseeded_candidates", "");
  for (std::size_t i = 0; i < unseeded.size(); ++i) {
    const std::string where = Indexed("unseeded_candidates", i);
    UnseededCandidate u;
    u.parent = CfId(r.Integer(unseeded[i], "parent", where, 0, n));
    u.cf = r.Cf(unseeded[i], "cf", where);
    u.kind = r.Named(unseeded[i], "kind", where, kinds, StepKindName);
    u.reason = r.Named(unseeded[i], "reason", where, reasons, UnseededReasonName);
    result->unseeded_candidates.push_back(u);
  }
  result->unseeded = static_cast<int>(result->unseeded_candidates.size());
}

}  // namespace

json RolesJson(unsigned roles) {
  json out = json::array();
  if (roles & kGoalRoot) out.push_back("goal");
  if (roles & kStartRoot) out.push_back("start");
  if (roles & kScenarioRoot) out.push_back("scenario");
  if (roles & kGuardedRoot) out.push_back("guarded");
  return out;
}

json GraphResultJson(const GraphResult& result) {
  json nodes = json::array();
  for (int i = 0; i < result.graph.num_nodes(); ++i) {
    const CfNode& n = result.graph.nodes()[i];
    nodes.push_back({{"id", i},
                     {"cf", n.cf.ToString()},
                     {"types", n.cf.TypeSummary()},
                     {"dof", DofJson(n.dof)},
                     {"seed", PoseJson(n.seed_X_BA)},
                     {"goal", n.goal},
                     {"roles", RolesJson(n.roles)},
                     {"depth", n.depth},
                     {"margin", Margin(n.margin)}});
  }
  json edges = json::array();
  for (const CfEdge& e : result.graph.edges()) {
    edges.push_back({{"parent", e.parent.value()},
                     {"child", e.child.value()},
                     {"kind", StepKindName(e.kind)},
                     {"step", IsTightening(e.kind) ? "tighten" : "relax"},
                     {"from", e.kind == StepKind::kAdd ? "" : e.from.ToString()},
                     {"to", e.kind == StepKind::kDrop ? "" : e.to.ToString()}});
  }
  json unseeded = json::array();
  for (const UnseededCandidate& u : result.unseeded_candidates) {
    unseeded.push_back({{"parent", u.parent.value()},
                        {"cf", u.cf.ToString()},
                        {"kind", StepKindName(u.kind)},
                        {"reason", UnseededReasonName(u.reason)},
                        {"detail", u.detail}});
  }
  const GraphCounters& c = result.counters;
  return {{"nodes", nodes},
          {"edges", edges},
          {"candidates", result.candidates},
          {"unseeded", result.unseeded},
          {"unseeded_candidates", unseeded},
          {"truncated", result.truncated},
          {"cut_by", result.truncated ? json(GraphBoundName(result.cut_by)) : json(nullptr)},
          {"counters",
           {{"constructed", c.constructed},
            {"searched", c.searched},
            {"guarded_motions", c.guarded_motions},
            {"tighten_steps", c.tighten_steps},
            {"tighten_not_one_step", c.tighten_not_one_step},
            {"tighten_no_margin", c.tighten_no_margin}}}};
}

json TaskRootsJson(const TaskGraph& task) {
  json roots = json::array();
  for (const GraphRoot& r : task.roots) {
    roots.push_back(
        {{"cf", r.cf.ToString()}, {"pose", PoseJson(r.seed_X_BA)}, {"roles", RolesJson(r.roles)}});
  }
  json walks = json::array();
  for (const PoseWalks& w : task.walks) {
    json cfs = json::array();
    for (const GoalCf& g : w.lmc.cfs) {
      cfs.push_back({{"cf", g.cf.ToString()}, {"pose", PoseJson(g.seed_X_BA)}});
    }
    walks.push_back({{"label", w.label},
                     {"cf", w.cf.ToString()},
                     {"pose", PoseJson(w.X_BA)},
                     {"walks", w.walks},
                     {"motions", w.lmc.motions},
                     {"kept", w.lmc.kept},
                     {"cfs", cfs}});
  }
  return {{"roots", roots}, {"walks", walks}};
}

LoadedGraph LoadGraphDocument(const std::string& path) {
  const Reader r(path);
  LoadedGraph loaded;
  try {
    ReadNodes(r, &loaded.result);
    ReadEdges(r, &loaded.result);
  } catch (const InputError& e) {
    const std::string message = e.what();
    if (message.rfind(path, 0) == 0) throw;
    throw InputError(path + ": " + message);
  }
  if (r.root().contains("contact_tolerance") && r.root()["contact_tolerance"].is_number()) {
    loaded.contact_tolerance = r.root()["contact_tolerance"].get<double>();
  }
  if (r.root().contains("scenario") && r.root()["scenario"].is_string()) {
    loaded.scenario = r.root()["scenario"].get<std::string>();
  }
  return loaded;
}

std::string GraphStatsText(const GraphStats& s, const GraphResult& result,
                           double contact_tolerance) {
  std::ostringstream out;
  out << "CFs: " << s.nodes << ", edges: " << s.edges << ", connected components: " << s.components
      << "\n";
  out << "CFs by dof (total t r):";
  for (const auto& [dof, count] : s.by_dof) {
    out << "  " << std::get<0>(dof) << " (" << std::get<1>(dof) << "t " << std::get<2>(dof)
        << "r): " << count;
  }
  out << "\nCFs by PC types:";
  for (const auto& [types, count] : s.by_types) out << "  " << types << ": " << count;
  out << "\nedges by step:";
  for (const auto& [kind, count] : s.edges_by_kind) out << "  " << kind << ": " << count;
  out << "\nunseeded candidates: " << result.unseeded_candidates.size();
  for (const auto& [reason, count] : s.unseeded_by_reason) out << "  " << reason << ": " << count;
  out << "\nsmallest margin: ";
  if (!s.smallest_margin_node.is_valid()) {
    out << "(no CFs)";
  } else {
    out << s.smallest_margin;
    if (contact_tolerance > 0.0) {
      out << " (" << s.smallest_margin / contact_tolerance << " contact tolerances)";
    }
    out << " at CF " << s.smallest_margin_node << " "
        << result.graph.nodes()[s.smallest_margin_node].cf.ToString();
    if (contact_tolerance > 0.0) {
      out << "; " << s.margins_below << " seeds below 100 contact tolerances";
    }
  }
  out << "\n";
  return out.str();
}

json GraphStatsJson(const GraphStats& s, const GraphResult& result) {
  json by_dof = json::array();
  for (const auto& [dof, count] : s.by_dof) {
    by_dof.push_back({{"total", std::get<0>(dof)},
                      {"t", std::get<1>(dof)},
                      {"r", std::get<2>(dof)},
                      {"count", count}});
  }
  json smallest = nullptr;
  if (s.smallest_margin_node.is_valid()) {
    smallest = {{"margin", Margin(s.smallest_margin)},
                {"node", s.smallest_margin_node.value()},
                {"cf", result.graph.nodes()[s.smallest_margin_node].cf.ToString()}};
  }
  return {{"nodes", s.nodes},
          {"edges", s.edges},
          {"components", s.components},
          {"by_dof", by_dof},
          {"by_types", s.by_types},
          {"edges_by_kind", s.edges_by_kind},
          {"unseeded_by_reason", s.unseeded_by_reason},
          {"smallest_margin", smallest},
          {"margins_below_100_tolerances", s.margins_below}};
}

}  // namespace cfplan::app
