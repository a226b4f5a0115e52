#pragma once
/// @file
/// A minimal fork-join loop over task indices, shared by the modules that run work on threads
/// (the graph's layers, the sampler's chains).

#include <functional>

namespace cfplan {

/// The number of threads `requested` means: itself when >= 1, else every core (at least 1).
int ThreadCount(int requested);

/// Runs task(i, worker) for i in [0, count) on min(threads, count) threads, the calling thread
/// among them (worker 0; the others 1, 2, ...), each task exactly once, in no particular order;
/// returns when all are done. `worker` lets a task use state kept per thread. The first
/// exception a task throws is rethrown here (the other tasks still run).
void ParallelFor(int count, int threads, const std::function<void(int task, int worker)>& task);

}  // namespace cfplan
