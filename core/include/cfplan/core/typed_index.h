#pragma once
/// @file
/// Typed element indices, so that a face index cannot be passed where an edge index is wanted
/// (after Drake's `type_safe_index.h`).

#include <cstddef>
#include <functional>
#include <ostream>

namespace cfplan {

/// A non-negative index into one kind of element array, tagged by `Tag`.
template <typename Tag>
class TypedIndex {
 public:
  /// An invalid index (-1).
  constexpr TypedIndex() = default;
  /// @param value the raw index, >= 0 for a valid index.
  constexpr explicit TypedIndex(int value) : value_(value) {}
  /// The raw index.
  constexpr int value() const { return value_; }
  /// True when the index is non-negative.
  constexpr bool is_valid() const { return value_ >= 0; }
  constexpr operator int() const { return value_; }  // NOLINT: indices are used as subscripts.
  /// The next index (for loops over all elements of a kind).
  constexpr TypedIndex& operator++() {
    ++value_;
    return *this;
  }
  constexpr bool operator==(TypedIndex other) const { return value_ == other.value_; }
  constexpr bool operator!=(TypedIndex other) const { return value_ != other.value_; }
  constexpr bool operator<(TypedIndex other) const { return value_ < other.value_; }

 private:
  int value_ = -1;
};

struct VertexTag {};
struct EdgeTag {};
struct FaceTag {};
/// Index of a polyhedron vertex.
using VertexIndex = TypedIndex<VertexTag>;
/// Index of a polyhedron edge.
using EdgeIndex = TypedIndex<EdgeTag>;
/// Index of a polyhedron face.
using FaceIndex = TypedIndex<FaceTag>;

}  // namespace cfplan

template <typename Tag>
struct std::hash<cfplan::TypedIndex<Tag>> {
  std::size_t operator()(cfplan::TypedIndex<Tag> index) const noexcept {
    return std::hash<int>()(index.value());
  }
};
