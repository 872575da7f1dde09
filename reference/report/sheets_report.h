// JSON sections and summary lines for the dual and the sheet decomposition: `dual`, `sheets`,
// `relations`, `matrix`, `main_sheets`, `complexity`, `profile` (docs/report.schema.json).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "reference/dual/fine_dual.h"
#include "reference/report/json_stream.h"
#include "reference/sheets/sheet_decomposition.h"

namespace hexproof {

// With `deferred`, the sheet and chord lists are written later (`dual` must outlive the writing).
nlohmann::json dual_json(const FineDual& dual, bool lists = true, DeferredJson* deferred = nullptr);
// Adds sheets, relations, matrix, main_sheets, complexity and profile to `doc`. With
// `deferred`, the sheet and relation lists are written later (`d` must outlive the writing).
// Without `components`, no sheet gets its component list (the explorer sends them as arrays).
void add_sheet_sections(nlohmann::json& doc, const SheetDecomposition& d, bool lists = true,
                        DeferredJson* deferred = nullptr, bool components = true);
std::string sheets_summary(const FineDual& dual, const SheetDecomposition& d);
// The relations' list alone, entries as in add_sheet_sections (the explorer takes the sheet
// sections without lists, then this one list).
nlohmann::json relation_list_json(const SheetDecomposition& d);

// The keys every relation entry starts with (I, a, b, kind, m), inside an object the caller
// opened: the sheets' and the chords' relation lists add their own after them.
// Relation r of d's relations, with its entry m from d's matrix.
template <class Ids>
void write_relation_keys(JsonWriter& w, const ClassDecomposition<Ids>& d, std::uint32_t r) {
  const auto& x = d.relations().list()[r];
  w.key("I");
  w.value(x.groups);
  w.key("a");
  w.value(x.a.value);
  w.key("b");
  w.value(x.b.value);
  w.key("kind");
  w.value(relation_kind_name(x.kind));
  w.key("m");
  w.value(d.matrix().value(r));
}

}  // namespace hexproof
