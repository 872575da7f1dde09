// Small helpers shared by the validator tests: build the topology, validate, and read the set
// of failing check names (the tests assert the full set, not just one name).
#pragma once

#include <set>
#include <string>

#include "reference/mesh/hex_mesh.h"
#include "reference/topology/topology.h"
#include "validators/validate.h"

namespace hexproof::testing {

inline validators::ValidationReport validate_mesh(const HexMesh& mesh, bool geometry = true) {
  const Topology topo = Topology::build(mesh);
  validators::ValidateOptions options;
  options.geometry = geometry;
  return validators::validate(mesh, topo, options);
}

// Names of the error checks that failed.
inline std::set<std::string> failed_checks(const validators::ValidationReport& r) {
  std::set<std::string> out;
  for (const validators::CheckResult& c : r.checks) {
    if (c.failed()) out.insert(c.name);
  }
  return out;
}

// Names of the warnings that fired.
inline std::set<std::string> warnings(const validators::ValidationReport& r) {
  std::set<std::string> out;
  for (const validators::CheckResult& c : r.checks) {
    if (c.severity != validators::Severity::kError && c.count > 0) out.insert(c.name);
  }
  return out;
}

inline const validators::CheckResult& check(const validators::ValidationReport& r, const std::string& name) {
  const validators::CheckResult* c = r.find(name);
  if (c == nullptr) throw std::runtime_error("no check named " + name);
  return *c;
}

}  // namespace hexproof::testing
