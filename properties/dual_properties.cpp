#include "properties/dual_properties.h"

#include <algorithm>
#include <vector>

#include "reference/mesh/reference_cell.h"
#include "validators/mitchell_checks.h"
#include "validators/validation_report.h"

using namespace hexproof::validators;

namespace hexproof::properties {
namespace {
std::string str(std::size_t x) { return std::to_string(x); }
}  // namespace

std::string every_hex_on_three_sheet_slots(const Topology& topo, const FineDual& dual) {
  std::size_t slots = 0;
  for (std::uint32_t s = 0; s < dual.sheet_count(); ++s) slots += dual.sheet(s).slot_count;
  if (slots != 3 * topo.hex_count())
    return "sheets hold " + str(slots) + " slots, the mesh has 3 H = " + str(3 * topo.hex_count());
  std::vector<std::uint32_t> twice(dual.sheet_count(), 0), thrice(dual.sheet_count(), 0);
  for (std::uint32_t h = 0; h < topo.hex_count(); ++h) {
    std::uint32_t sheet[3];
    for (int a = 0; a < 3; ++a) {
      sheet[a] = dual.sheet_of_slot(HexId(h), a);
      if (sheet[a] >= dual.sheet_count()) return "hex " + str(h) + " axis " + str(a) + " has no sheet";
      for (int k = 0; k < 4; ++k) {
        if (dual.sheet_of_edge(topo.hex_edge(HexId(h), 4 * a + k)) != sheet[a])
          return "hex " + str(h) + ": an edge along axis " + str(a) + " is on another sheet than the slot";
      }
      const auto hexes = dual.sheet_hexes(sheet[a]);
      if (!std::binary_search(hexes.begin(), hexes.end(), HexId(h)))
        return "sheet " + str(sheet[a]) + " does not list hex " + str(h);
    }
    const bool ab = sheet[0] == sheet[1], bc = sheet[1] == sheet[2], ac = sheet[0] == sheet[2];
    if (ab && bc) {
      ++thrice[sheet[0]];
    } else if (ab || ac) {
      ++twice[sheet[0]];
    } else if (bc) {
      ++twice[sheet[1]];
    }
  }
  for (std::uint32_t s = 0; s < dual.sheet_count(); ++s) {
    if (dual.sheet(s).hexes_crossed_twice != twice[s] || dual.sheet(s).hexes_crossed_three_times != thrice[s])
      return "sheet " + str(s) + " records other self-crossings than its slots show";
  }
  return {};
}

std::string sheet_edges_partition_mesh_edges(const Topology& topo, const FineDual& dual) {
  std::vector<std::uint32_t> count(dual.sheet_count(), 0);
  for (std::uint32_t e = 0; e < topo.edge_count(); ++e) {
    const std::uint32_t s = dual.sheet_of_edge(EdgeId(e));
    if (s >= dual.sheet_count()) return "edge " + str(e) + " is on no sheet";
    ++count[s];
  }
  for (std::uint32_t s = 0; s < dual.sheet_count(); ++s) {
    if (count[s] != dual.sheet(s).edge_count)
      return "sheet " + str(s) + " records " + str(dual.sheet(s).edge_count) + " edges, " + str(count[s]) +
             " map to it";
    if (count[s] == 0) return "sheet " + str(s) + " is empty";
  }
  return {};
}

std::string chord_faces_partition_faces(const Topology& topo, const FineDual& dual) {
  std::vector<std::uint32_t> count(dual.chord_count(), 0);
  for (std::uint32_t f = 0; f < topo.face_count(); ++f) {
    const std::uint32_t c = dual.chord_of_face(FaceId(f));
    if (c >= dual.chord_count()) return "face " + str(f) + " is on no chord";
    ++count[c];
  }
  for (std::uint32_t h = 0; h < topo.hex_count(); ++h) {
    for (int a = 0; a < 3; ++a) {
      const std::uint32_t c = dual.chord_of_slot(HexId(h), a);
      if (dual.chord_of_face(topo.hex_face(HexId(h), 2 * a)) != c ||
          dual.chord_of_face(topo.hex_face(HexId(h), 2 * a + 1)) != c)
        return "hex " + str(h) + ": chord slot " + str(a) + " is not the chord of its two faces across that axis";
    }
  }
  for (std::uint32_t c = 0; c < dual.chord_count(); ++c) {
    const std::size_t faces = dual.chord(c).length + (dual.chord(c).closed ? 0 : 1);
    if (count[c] != faces)
      return "chord " + str(c) + " of length " + str(dual.chord(c).length) + " has " + str(count[c]) + " faces";
  }
  return {};
}

std::string chords_walk_through_shared_faces(const Topology& topo, const FineDual& dual) {
  const auto faces_on = [&](HexId h, std::uint32_t c) {
    std::vector<std::uint32_t> f;
    for (int k = 0; k < 6; ++k) {
      const FaceId x = topo.hex_face(h, k);
      if (dual.chord_of_face(x) == c) f.push_back(x.value);
    }
    return f;
  };
  const auto share = [&](HexId a, HexId b, std::uint32_t c) {
    for (std::uint32_t f : faces_on(a, c)) {
      for (HalfFace hf : topo.face_halffaces(FaceId(f))) {
        if (hf.hex() == b) return true;
      }
    }
    return false;
  };
  for (std::uint32_t c = 0; c < dual.chord_count(); ++c) {
    const auto hexes = dual.chord_hexes(c);
    if (hexes.size() != dual.chord(c).length)
      return "chord " + str(c) + " lists another number of hexes than its length";
    for (std::size_t i = 1; i < hexes.size(); ++i) {
      if (!share(hexes[i - 1], hexes[i], c))
        return "chord " + str(c) + ": hexes " + str(hexes[i - 1].value) + " and " + str(hexes[i].value) +
               " share no face of the chord";
    }
    if (dual.chord(c).closed) {
      if (!share(hexes.back(), hexes.front(), c)) return "closed chord " + str(c) + " does not close";
    } else {
      for (HexId end : {hexes.front(), hexes.back()}) {
        bool on_boundary = false;
        for (std::uint32_t f : faces_on(end, c)) on_boundary |= topo.face_on_boundary(FaceId(f));
        if (!on_boundary) return "open chord " + str(c) + " ends inside the mesh at hex " + str(end.value);
      }
    }
  }
  return {};
}

std::string no_chord_visits_a_hex_twice_in_a_row(const FineDual& dual) {
  for (std::uint32_t c = 0; c < dual.chord_count(); ++c) {
    const auto hexes = dual.chord_hexes(c);
    for (std::size_t i = 1; i < hexes.size(); ++i) {
      if (hexes[i] == hexes[i - 1]) return "chord " + str(c) + " visits hex " + str(hexes[i].value) + " twice in a row";
    }
    if (dual.chord(c).closed && hexes.size() > 1 && hexes.front() == hexes.back())
      return "closed chord " + str(c) + " returns to hex " + str(hexes.front().value) + " at once";
  }
  return {};
}

std::string sheet_surfaces_are_surfaces(const FineDual& dual) {
  for (std::uint32_t s = 0; s < dual.sheet_count(); ++s) {
    const DualSheet& d = dual.sheet(s);
    const std::int64_t chi_b = d.euler + static_cast<std::int64_t>(d.boundary_loops);
    if (chi_b > 2) return "sheet " + str(s) + ": chi + boundary loops = " + std::to_string(chi_b) + " > 2";
    if (d.orientable && chi_b % 2 != 0)
      return "orientable sheet " + str(s) + " has odd chi + boundary loops " + std::to_string(chi_b);
    if (!d.orientable && chi_b > 1) return "non-orientable sheet " + str(s) + " has chi + loops > 1";
    if (d.closed != (d.boundary_loops == 0))
      return "sheet " + str(s) + ": closed but with boundary loops, or open without";
    const bool ring = d.orientable && d.euler == 0 && d.boundary_loops == 2;
    if (d.ring != ring) return "sheet " + str(s) + ": ring flag disagrees with chi and loops";
  }
  return {};
}

std::string mitchell_conditions_hold(const HexMesh& mesh, const Topology& topo) {
  ValidationReport report;
  add_mitchell_checks(mesh, topo, report);
  for (const CheckResult& c : report.checks) {
    if (c.failed()) {
      std::string s = c.name;
      s += " fails on ";
      s += std::to_string(c.count);
      s += " ";
      s += c.element;
      s += "(s)";
      return s;
    }
  }
  if (report.checks.size() < 7) return "the validator ran " + str(report.checks.size()) + " of Mitchell's 7 checks";
  return {};
}

}  // namespace hexproof::properties
