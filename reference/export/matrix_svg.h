// The matrix view of [Xu18] §5 as SVG: one row and column per class (sheet or chord),
// ordered by importance (row sum of the off-diagonal entries, highest first; ties by id);
// coloured disks for the relations (blue adjacent, green intersecting, red hybrid), their size
// and saturation growing with the entry; dark grey squares on the diagonal sized and shaded by
// c_i; labels and a legend.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

#include "reference/matrix/complexity_matrix.h"

namespace hexproof {

// The matrix restricted to `members` (e.g. all sheets, or the main sheets), titled `title`.
// Throws UsageError when a member is >= matrix.size() or listed twice.
std::string matrix_svg(const ComplexityMatrix& matrix, std::span<const std::uint32_t> members, const std::string& title,
                       const std::string& label_prefix = "S");
// Throws as matrix_svg does, and std::runtime_error naming the path when it cannot be written.
void write_matrix_svg(const ComplexityMatrix& matrix, std::span<const std::uint32_t> members, const std::string& title,
                      const std::filesystem::path& path, const std::string& label_prefix = "S");

}  // namespace hexproof
