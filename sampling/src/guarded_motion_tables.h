#pragma once
// Internal to guarded_motion*.cc: the element tables of GuardedMotions and the event context of
// one CF at a pose.

#include "cfplan/sampling/guarded_motion.h"
#include "contact_events.h"
#include "sampling_geometry.h"

namespace cfplan {

struct GuardedMotions::Tables {
  sampling_internal::PolyhedronTables A, B;
};

namespace sampling_internal {

// The event context of the pair with the PCs of `cf` as anchors (their own contact regions do
// not count as new contacts).
EventContext AnchoredContext(const ContactPair& pair, const PolyhedronTables& tables_A,
                             const PolyhedronTables& tables_B, const ContactFormation& cf);

}  // namespace sampling_internal
}  // namespace cfplan
