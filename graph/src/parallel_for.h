#pragma once
// Internal to the generator: a minimal fork-join loop over task indices.

#include <functional>

namespace cfplan::graph_internal {

// The number of threads `requested` means: itself when >= 1, else every core (at least 1).
int ThreadCount(int requested);

// Runs task(i) for i in [0, count) on `threads` threads (the calling thread among them), each
// task exactly once, in no particular order; returns when all are done. The first exception a
// task throws is rethrown here (the other tasks still run).
void ParallelFor(int count, int threads, const std::function<void(int)>& task);

}  // namespace cfplan::graph_internal
