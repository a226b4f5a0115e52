#include "scenario_structure.h"

#include <map>
#include <sstream>
#include <vector>

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/mark.h>
#include <yaml-cpp/parser.h>
#include <yaml-cpp/yaml.h>

#include "cfplan/core/error.h"

namespace cfplan::internal {
namespace {

std::string Location(const std::string& file, const YAML::Mark& mark) {
  return StrCat(file, ":", mark.line + 1, ":", mark.column + 1);
}

// Tracks the open mappings and sequences; each node event tells its parent that a key or a value
// (or an item) arrived.
class StructureChecker final : public YAML::EventHandler {
 public:
  explicit StructureChecker(std::string file) : file_(std::move(file)) {}

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { Node(mark, "~"); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    const auto found = scalar_anchors_.find(anchor);
    Node(mark, found != scalar_anchors_.end() ? found->second : "*alias");
  }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                const std::string& value) override {
    if (anchor != YAML::NullAnchor) scalar_anchors_[anchor] = value;
    Node(mark, value);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    Open(mark, false);
  }
  void OnSequenceEnd() override { frames_.pop_back(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    Open(mark, true);
  }
  void OnMapEnd() override { frames_.pop_back(); }

 private:
  struct Frame {
    bool map = false;
    bool expect_key = true;
    std::string path;                         // key path of this container ("" at the root)
    std::string current;                      // path of the entry being read
    std::size_t items = 0;                    // sequence items so far
    std::map<std::string, std::string> keys;  // key -> "line:column" of its first occurrence
  };

  // A node starts: tell its parent; `text` is a scalar's value (a key's name), or "" for a
  // container.
  void Node(const YAML::Mark& mark, const std::string& text, bool container = false) {
    if (frames_.empty()) return;
    Frame& parent = frames_.back();
    if (!parent.map) {
      parent.current = StrCat(parent.path, "[", parent.items++, "]");
      return;
    }
    if (!parent.expect_key) {
      parent.expect_key = true;
      return;
    }
    parent.expect_key = false;
    const std::string key = container ? "<non-scalar key>" : text;
    parent.current = parent.path.empty() ? key : parent.path + "." + key;
    if (container) return;
    const auto [first, inserted] =
        parent.keys.emplace(key, StrCat(mark.line + 1, ":", mark.column + 1));
    CFPLAN_THROW_UNLESS(inserted, Location(file_, mark), ": duplicate key '", parent.current,
                        "' (first at ", first->second, "); a key may appear once in a mapping");
  }

  void Open(const YAML::Mark& mark, bool map) {
    Node(mark, "", true);
    Frame frame;
    frame.map = map;
    frame.path = frames_.empty() ? "" : frames_.back().current;
    frames_.push_back(std::move(frame));
  }

  std::string file_;
  std::vector<Frame> frames_;
  std::map<YAML::anchor_t, std::string> scalar_anchors_;
};

}  // namespace

void CheckScenarioStructure(const std::string& yaml_text, const std::string& file) {
  std::istringstream in(yaml_text);
  YAML::Parser parser(in);
  StructureChecker checker(file);
  if (!parser.HandleNextDocument(checker)) return;
  // A second document: yaml-cpp's Load would ignore it silently.
  struct SecondDocument final : YAML::EventHandler {
    YAML::Mark mark;
    bool seen = false;
    void OnDocumentStart(const YAML::Mark& m) override {
      mark = m;
      seen = true;
    }
    void OnDocumentEnd() override {}
    void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
    void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
    void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  const std::string&) override {}
    void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                         YAML::EmitterStyle::value) override {}
    void OnSequenceEnd() override {}
    void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                    YAML::EmitterStyle::value) override {}
    void OnMapEnd() override {}
  } second;
  if (parser.HandleNextDocument(second) && second.seen) {
    throw InputError(StrCat(Location(file, second.mark),
                            ": a second YAML document; a scenario file holds one document"));
  }
}

}  // namespace cfplan::internal
