// SamplerState: the tables, event contexts and validity verdict the paper's functions share
// during one request (paper_sampler.h).

#include "paper_sampler.h"

#include <array>

#include "cfplan/core/element_topology.h"
#include "cfplan/core/validity.h"
#include "cfplan/sampling/sampling_tolerances.h"

namespace cfplan::sampling_internal {

SamplerState::SamplerState(const ContactPair& pair_in, const SampleOptions& request_in)
    : pair(pair_in), request(request_in) {
  tables_A = BuildTables(pair.moving());
  tables_B = BuildTables(pair.fixed());
  events.pair = &pair;
  events.tables_A = &tables_A;
  events.tables_B = &tables_B;
  events.on_element_tol = kEventOnElementFactor * pair.tolerances().length;
  limit = pair.moving().diagonal() + pair.fixed().diagonal();
  StartChain(RandomGenerator());
}

void SamplerState::StartChain(const RandomGenerator& chain_rng) {
  rng = chain_rng;
  stats = SampleStats();
  projection_translation = kProjectionInitialTranslation * pair.moving().diagonal();
  projection_rotation = kProjectionInitialRotation;
  last_rejected = false;
}

bool SamplerState::IsValid(const Eigen::Isometry3d& X_BA) const {
  return IsValidConfiguration(pair, request.cf, X_BA, request.globally_valid);
}

const EventContext& SamplerState::Events(const PrincipalContact* anchor1,
                                         const PrincipalContact* anchor2,
                                         const PrincipalContact* exclude,
                                         const PrincipalContact* exclude_b) {
  std::array<ElementRef, 8> key;  // absent arguments stay at index -1
  int k = 0;
  for (const PrincipalContact* pc : {anchor1, anchor2, exclude, exclude_b}) {
    if (pc) {
      key[k] = pc->a;
      key[k + 1] = pc->b;
    }
    k += 2;
  }
  auto [it, added] = contexts_.try_emplace(key, events);
  EventContext& ctx = it->second;
  if (added) {
    if (anchor1) ctx.AddAnchor(*anchor1);
    if (anchor2) ctx.AddAnchor(*anchor2);
    if (exclude) {
      ctx.exclude_A.push_back(ClosureOf(pair.moving(), exclude->a));
      ctx.exclude_B.push_back(ClosureOf(pair.fixed(), exclude->b));
    }
    if (exclude_b) ctx.exclude_B.push_back(ClosureOf(pair.fixed(), exclude_b->b));
  }
  return ctx;
}

PcGeometry SamplerState::Geometry(const PrincipalContact& pc, const Eigen::Isometry3d& X_BA) {
  return ComputePcGeometry(pair, tables_A, tables_B, pc, X_BA, rng);
}

}  // namespace cfplan::sampling_internal
