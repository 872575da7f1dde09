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
template <class Ids>
std::string matrix_svg(const ComplexityMatrix<Ids>& matrix, std::span<const typename Ids::ClassId> members,
                       const std::string& title, const std::string& label_prefix = "S");
// Throws as matrix_svg does, and std::runtime_error naming the path when it cannot be written.
template <class Ids>
void write_matrix_svg(const ComplexityMatrix<Ids>& matrix, std::span<const typename Ids::ClassId> members,
                      const std::string& title, const std::filesystem::path& path, const std::string& label_prefix = "S");

extern template std::string matrix_svg(const SheetMatrix&, std::span<const SheetId>, const std::string&,
                                       const std::string&);
extern template std::string matrix_svg(const ChordMatrix&, std::span<const ChordId>, const std::string&,
                                       const std::string&);
extern template void write_matrix_svg(const SheetMatrix&, std::span<const SheetId>, const std::string&,
                                      const std::filesystem::path&, const std::string&);
extern template void write_matrix_svg(const ChordMatrix&, std::span<const ChordId>, const std::string&,
                                      const std::filesystem::path&, const std::string&);

}  // namespace hexproof
