#include "properties/self_touching_properties.h"

#include <vector>

#include "reference/common/union_find.h"

using namespace hexproof::detail;

namespace hexproof::properties {

std::string sheets_are_fine_sheet_link_classes(const BaseComplex& bc, const FineDual& fine,
                                               const BaseComplexSheets& sheets) {
  const auto nl = static_cast<std::uint32_t>(bc.link_count());
  // Links 0..nl-1, then fine sheets.
  UnionFind uf(nl + fine.sheet_count());
  for (std::uint32_t l = 0; l < nl; ++l) {
    for (EdgeId e : bc.link_edges(LinkId(l))) uf.unite(l, nl + fine.sheet_of_edge(e));
  }
  // The two partitions of the links agree when the map class -> sheet is a bijection.
  std::vector<std::uint32_t> sheet_of_class(nl + fine.sheet_count(), kNone);
  std::vector<std::uint32_t> class_of_sheet(sheets.sheet_count(), kNone);
  for (std::uint32_t l = 0; l < nl; ++l) {
    const std::uint32_t r = uf.find(l), s = sheets.sheet_of_link(LinkId(l)).value;
    if (s == kNone) return "link " + std::to_string(l) + " is in no base-complex sheet";
    if (sheet_of_class[r] == kNone) sheet_of_class[r] = s;
    if (class_of_sheet[s] == kNone) class_of_sheet[s] = r;
    if (sheet_of_class[r] != s || class_of_sheet[s] != r)
      return "link " + std::to_string(l) + " is in base-complex sheet " + std::to_string(s) +
             ", but the links it shares fine sheets with are in sheet " + std::to_string(sheet_of_class[r]);
  }
  return {};
}

std::string every_visit_is_a_face(const BaseComplex& bc, const DualSurface& dual) {
  const std::string name = "dual surface of sheet " + std::to_string(dual.sheet.value);
  for (ComponentId c : dual.unordered_components) {
    // A ring's links all run along its one direction: 4 block edges unless a twist joined them.
    const ComponentKind kind = bc.component(c).kind;
    if (kind == ComponentKind::kCube || (kind == ComponentKind::kRing && bc.block_edges(c).size() == 4))
      return name + ": a visit of " + component_kind_name(kind) + " component " + std::to_string(c.value) +
             " has no face";
  }
  if (dual.surface.face_count() + dual.unordered_components.size() != dual.visits)
    return name + ": " + std::to_string(dual.visits) + " visits but " + std::to_string(dual.surface.face_count()) +
           " faces";
  for (std::uint32_t f = 0; f < dual.surface.face_count(); ++f) {
    if (dual.surface.face_vertices(f).size() < 3)
      return name + ": face " + std::to_string(f) + " has " + std::to_string(dual.surface.face_vertices(f).size()) +
             " corners";
  }
  return {};
}

}  // namespace hexproof::properties
