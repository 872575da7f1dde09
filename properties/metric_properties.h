// Properties of the enhanced adjacency matrix M, its norms and the main-sheet selection (seed
// 000 section 4.4, docs/definitions.md "Matrix profiles"). Each returns an empty string when it
// holds and a description of the first violation otherwise.
#pragma once

#include <string>

#include "reference/sheets/sheet_decomposition.h"

namespace hexproof::properties {

// Every relation's m_ij follows its kind (adjacent p, intersecting I, hybrid (p + 1) I; the
// kind is adjacent exactly when no cell is shared and, in the paper profile, hybrid exactly
// when also p > 0), with 0 <= p (and p <= 1/2 in the paper profile, since the shared sides
// are sides of both sheets), I <= shared cells, and I > 0 exactly when some cell is shared.
std::string matrix_entries_follow_the_formula(const SheetDecomposition& d);
// The diagonal of the full and of the main matrix is what the profile defines, recomputed from
// the off-diagonal entries of the subset: paper c_i = mean of the row's nonzero entries + I2 +
// (I3 + 1)^2, xu2018-code c_i = sum of the row.
std::string diagonal_entries_follow_the_profile(const SheetDecomposition& d);
// ||M||_F^2 = sum c_i^2 + ||M - diag||_F^2 and ||M - diag||_F^2 = 2 sum over related pairs of
// m_ij^2, for the full and the main matrix; the score is ||M - diag||_F / |set|.
std::string frobenius_norms_add_up(const SheetDecomposition& d);
// Norms ordered as the definitions allow: ||M - diag||_F <= ||M||_F for both matrices, and in
// the paper profile ||M_main||_F >= sqrt(|main|) (every c_i >= 1).
std::string norms_ordered(const SheetDecomposition& d);
// The main set is increasing, distinct, within range and non-empty exactly when some sheet
// has components; the main metrics are those of that set, and effectiveness = ||M_main||_F /
// ||M_all||_F (0 when there are no sheets).
std::string main_selection_well_formed(const SheetDecomposition& d);
// Effectiveness is bounded. Paper profile: positive when there is a sheet, and at most
// sqrt((D + O)^2 + O_main^2) / ||M_all||_F <= the golden ratio (1.618...), where D =
// ||diag(M_all)||, O = ||M_all - diag||_F, O_main = ||M_main - diag||_F (a main row's mean of
// nonzero entries is at most the full row's largest entry). xu2018-code profile: in [0, 1] (a
// subset's row sums and entries are restrictions of the full ones), and 0 exactly when no two
// main sheets are related (the whole main matrix is then 0).
std::string effectiveness_bounded(const SheetDecomposition& d);

// The universal bound on effectiveness in the paper profile: (1 + sqrt 5) / 2.
inline constexpr double kPaperEffectivenessBound = 1.6180339887498949;

}  // namespace hexproof::properties
