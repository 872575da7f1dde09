// The floating-point half of the geometric checks (geometric_checks.h), for a batch of hexes at
// once: one hex per lane in structure-of-arrays form, so that the compiler vectorises every loop
// (two lanes per SSE2 instruction). Per corner: the Jacobian determinant, its sign where the
// floating-point filter decides it, and the determinant of the unit edge vectors; per hex: the
// determinant of the unit principal axes. Each lane does exactly the IEEE operations, in the same
// order on the same values, that a hex at a time would do, so the bits do not depend on the
// batching (tests/validators/hex_measures_test.cpp compares with a hex-at-a-time transcription).
#pragma once

#include <array>
#include <cstddef>

namespace hexproof::validators::detail {

// Lanes per batch of the geometric checks; hex_geometry's single hex takes a batch of 2 (one
// SSE2 vector).
inline constexpr std::size_t kHexLanes = 16;
template <std::size_t N>
using Lanes = std::array<double, N>;

// The filter's answer where it cannot decide: the exact predicate must (geometric_checks.cpp).
inline constexpr double kUndecidedSign = 2;

template <std::size_t N>
struct HexBatch {
  // Corner points in reference_cell.h order, one hex per lane; every lane is computed (fill the
  // unused ones with a copy of a used one) and must hold finite coordinates.
  std::array<Lanes<N>, 8> x{}, y{}, z{};
};

template <std::size_t N>
struct HexBatchMeasures {
  // det(p[n0] - p[c], p[n1] - p[c], p[n2] - p[c]) for the neighbours n of cell::kCornerNeighbours[c].
  std::array<Lanes<N>, 8> corner_jacobian{};
  // +1 or -1 where Shewchuk's forward error bound proves that sign, else kUndecidedSign.
  std::array<Lanes<N>, 8> filtered_sign{};
  // |det| of the same three edge vectors scaled to unit length; 0 when one of them is zero.
  std::array<Lanes<N>, 8> unit_magnitude{};
  // det of the three principal axes (sums of the four edges of a direction) scaled to unit
  // length; 0 when one of them is zero.
  Lanes<N> centre{};
};

// Defined for N = kHexLanes and N = 2 (hex_measures.cpp).
template <std::size_t N>
void measure_hex_batch(const HexBatch<N>& in, HexBatchMeasures<N>& out);

}  // namespace hexproof::validators::detail
