// The option structs' old names (before they were all `*Options`) stay as deprecated aliases
// until 1.0, and so do ElementRef's factories taking a plain int (before they took the typed
// index), so that a consumer written against 0.1.0 still compiles (with a warning). Checked at
// compile time: this file does not build if an alias is missing or names another type, or a
// factory is missing or makes another element.

#include <type_traits>

#include "cfplan/core/contact.h"
#include "cfplan/core/contact_pair.h"
#include "cfplan/core/mesh_import.h"
#include "cfplan/core/scenario.h"
#include "cfplan/sampling/contact_sampler.h"
#include "cfplan/sampling/guarded_motion.h"
#include "cfplan/sampling/seed_search.h"

namespace cfplan {
namespace {

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdeprecated-declarations"
static_assert(std::is_same_v<ImportParams, ImportOptions>);
static_assert(std::is_same_v<ScenarioLoadParams, ScenarioLoadOptions>);
static_assert(std::is_same_v<ContactPairParams, ContactPairOptions>);
static_assert(std::is_same_v<SampleRequest, SampleOptions>);
static_assert(std::is_same_v<FreeMotionParams, FreeMotionOptions>);
static_assert(std::is_same_v<SeedConstructionParams, SeedConstructionOptions>);
static_assert(std::is_same_v<SeedMarginParams, SeedMarginOptions>);
static_assert(ElementRef::Vertex(3) == ElementRef::Vertex(VertexIndex(3)));
static_assert(ElementRef::Edge(7) == ElementRef::Edge(EdgeIndex(7)));
static_assert(ElementRef::Face(1) == ElementRef::Face(FaceIndex(1)));
#pragma GCC diagnostic pop

}  // namespace
}  // namespace cfplan
