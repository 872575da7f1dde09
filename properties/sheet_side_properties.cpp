#include "properties/sheet_side_properties.h"

#include <algorithm>
#include <array>
#include <vector>

namespace hexproof::properties {
namespace {

using u32 = std::uint32_t;
std::string str(std::size_t x) { return std::to_string(x); }

bool holds_link_of(const BaseComplex& bc, const BaseComplexSheets& sh, u32 patch, SheetId sheet) {
  const auto links = bc.patch_links(PatchId(patch));
  return std::any_of(links.begin(), links.end(), [&](LinkId l) { return sh.sheet_of_link(l) == sheet; });
}

// The patches of component c holding none of `links`.
std::vector<u32> patches_free_of(const BaseComplex& bc, u32 c, std::span<const u32> links) {
  std::vector<u32> out;
  for (PatchId p : bc.component_patches(ComponentId(c))) {
    const auto pl = bc.patch_links(p).raw();
    const bool holds = std::any_of(pl.begin(), pl.end(), [&](u32 l) {
      return std::find(links.begin(), links.end(), l) != links.end();
    });
    if (!holds) out.push_back(p.value);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

bool share_a_link(const BaseComplex& bc, u32 p, u32 q) {
  const auto a = bc.patch_links(PatchId(p)).raw(), b = bc.patch_links(PatchId(q)).raw();
  return std::any_of(a.begin(), a.end(), [&](u32 l) { return std::find(b.begin(), b.end(), l) != b.end(); });
}

std::vector<u32> sides_in(IdSpan<PatchId> sides, const std::vector<u32>& patches_of_c) {
  std::vector<u32> out;
  for (const u32 p : sides.raw()) {
    if (std::binary_search(patches_of_c.begin(), patches_of_c.end(), p)) out.push_back(p);
  }
  return out;
}

}  // namespace

std::string side_patches_recounted(const BaseComplex& bc, const SheetDecomposition& d) {
  const BaseComplexSheets& sh = d.sheets();
  for (SheetId s : sh.sheet_ids()) {
    std::vector<u32> sides;
    for (ComponentId c : sh.components(s)) {
      for (PatchId p : bc.component_patches(c)) {
        if (!holds_link_of(bc, sh, p.value, s)) sides.push_back(p.value);
      }
    }
    std::sort(sides.begin(), sides.end());
    sides.erase(std::unique(sides.begin(), sides.end()), sides.end());
    const auto listed = sh.side_patches(s).raw();
    if (!std::equal(sides.begin(), sides.end(), listed.begin(), listed.end()))
      return "sheet " + str(s.value) + " lists " + str(listed.size()) + " side patches, " + str(sides.size()) +
             " of its components' patches hold none of its links";
    if (d.profile() == MetricProfile::kPaper) {
      const auto profiled = d.side_patches(s).raw();
      if (!std::equal(sides.begin(), sides.end(), profiled.begin(), profiled.end()))
        return "sheet " + str(s.value) + ": the paper profile's side patches differ from the paper's rule";
    }
  }
  return {};
}

std::string cube_sheet_sides_are_parallel_pairs(const BaseComplex& bc, const SheetDecomposition& d) {
  const BaseComplexSheets& sh = d.sheets();
  for (ComponentId c : bc.components()) {
    const ComponentInfo& info = bc.component(c);
    if (info.kind != ComponentKind::kCube || info.touches_itself) continue;
    std::vector<u32> patches(bc.component_patches(c).raw().begin(), bc.component_patches(c).raw().end());
    std::sort(patches.begin(), patches.end());
    std::array<std::vector<u32>, 3> faces;
    std::array<SheetId, 3> sheet{};
    const std::string where = "cube component " + str(c.value);
    for (u32 dir = 0; dir < 3; ++dir) {
      faces[dir] = patches_free_of(bc, c.value, bc.component_direction_links(c, dir).raw());
      if (faces[dir].size() != 2)
        return where + ": " + str(faces[dir].size()) + " patches hold no link of direction " + str(dir) + ", not 2";
      if (share_a_link(bc, faces[dir][0], faces[dir][1]))
        return where + ": its two patches across direction " + str(dir) + " share a link";
      sheet[dir] = sh.sheet_of(c, dir);
      const auto visits = sh.visits(sheet[dir]);
      const auto v = std::find_if(visits.begin(), visits.end(), [&](const SheetVisit& x) { return x.component == c; });
      if (v == visits.end()) return where + ": sheet " + str(sheet[dir].value) + " of its direction does not visit it";
      if (v->multiplicity == 1 && sides_in(sh.side_patches(sheet[dir]), patches) != faces[dir])
        return where + ": sheet " + str(sheet[dir].value) + " does not have exactly the two patches across direction " +
               str(dir) + " as its sides there";
    }
    for (u32 i = 0; i < 3; ++i) {
      for (u32 j = i + 1; j < 3; ++j) {
        if (sheet[i] == sheet[j]) continue;
        const std::vector<u32> a = sides_in(sh.side_patches(sheet[i]), patches);
        const std::vector<u32> b = sides_in(sh.side_patches(sheet[j]), patches);
        std::vector<u32> common;
        std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(common));
        if (!common.empty())
          return where + ": sheets " + str(sheet[i].value) + " and " + str(sheet[j].value) + " cross there and share side patch " +
                 str(common[0]);
      }
    }
  }
  if (d.profile() != MetricProfile::kPaper) return {};
  for (std::size_t r = 0; r < d.relations().list().size(); ++r) {
    const SheetDecomposition::Relation& x = d.relations().list()[r];
    const auto a = sh.side_patches(x.a).raw(), b = sh.side_patches(x.b).raw();
    std::vector<u32> common;
    std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(common));
    if (common.empty() && d.matrix().p(static_cast<u32>(r)) != 0)
      return "sheets " + str(x.a.value) + " and " + str(x.b.value) + " share no side patch but p = " +
             std::to_string(d.matrix().p(static_cast<u32>(r)));
    if (common.size() != x.shared_sides)
      return "sheets " + str(x.a.value) + " and " + str(x.b.value) + " share " + str(common.size()) + " side patches, the relation says " +
             str(x.shared_sides);
  }
  return {};
}

}  // namespace hexproof::properties
