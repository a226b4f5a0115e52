#pragma once
// The temporaries of uncommitted output transactions (atomic_file.h), in a fixed table that a
// signal handler can walk without allocating or locking.

namespace cfplan::internal {

/// Records `path` as a temporary to remove on a fatal signal.
/// @returns the slot to pass to UnregisterTemporary, or -1 when the table is full or the path
///          too long (the temporary is then only removed by its transaction).
int RegisterTemporary(const char* path) noexcept;

/// Forgets the temporary in `slot` (it was renamed or removed); -1 is ignored.
void UnregisterTemporary(int slot) noexcept;

/// Unlinks every registered temporary. Async-signal-safe.
void UnlinkRegisteredTemporaries() noexcept;

}  // namespace cfplan::internal
