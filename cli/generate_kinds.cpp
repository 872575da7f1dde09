#include "cli/generate_kinds.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "cli/output.h"
#include "reference/io/mesh_io.h"
#include "reference/mesh/errors.h"
#include "reference/topology/topology.h"
#include "validators/validate.h"

using namespace hexproof::validators;

namespace hexproof::cli::generate {
namespace {

// One item of a number list: a finite number, all of it.
const CLI::Validator kFiniteNumber(
    [](std::string& item) -> std::string {
      double v = 0;
      const auto r = std::from_chars(item.data(), item.data() + item.size(), v);
      if (r.ec != std::errc() || r.ptr != item.data() + item.size() || !std::isfinite(v)) {
        return "'" + item + "' is not a finite number";
      }
      return {};
    },
    "FINITE");

// pillow and cut can be given shrink sets whose hexes meet the rest only along an edge or at a
// corner; the pillow of such a set is not a manifold mesh. Refused, with the failed checks,
// rather than written.
std::string failed_checks(const HexMesh& m) {
  const Topology topo = Topology::build(m);
  const ValidationReport report = validate(m, topo);
  std::string failed;
  for (const CheckResult& c : report.checks) {
    if (!c.failed()) continue;
    if (!failed.empty()) failed += ", ";
    failed += c.name;
  }
  return failed;
}

// make(), with the input file named in the errors that concern it (ParseError already does).
HexMesh make_naming_input(const std::string& input, const std::function<HexMesh()>& make) {
  if (input.empty()) return make();
  try {
    return make();
  } catch (const ParseError&) {
    throw;
  } catch (const InvalidMeshError& e) {
    throw InvalidMeshError(input + ": " + e.what());
  } catch (const InputError& e) {
    throw InputError(input + ": " + e.what());
  } catch (const std::invalid_argument& e) {
    throw UsageError(input + ": " + e.what());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(input + ": " + e.what());
  }
}

}  // namespace

void add_output(CLI::App* kind, std::string& path) {
  kind->add_option("-o,--output", path, "File to write (.mesh, .vtk, .vtu, + .gz)")->required();
}

void add_input(CLI::App* kind, std::string& path) { kind->add_option("input", path, "Mesh to read")->required(); }

CLI::Option* add_numbers(CLI::App* kind, const std::string& name, std::vector<double>& values, int n,
                         const std::string& description) {
  return kind->add_option(name, values, description)
      ->delimiter(',')
      ->expected(n)
      ->allow_extra_args(false)
      ->type_name("FLOAT")
      ->check(kFiniteNumber);
}

CLI::Option* add_ids(CLI::App* kind, const std::string& name, std::vector<std::uint32_t>& ids, int n,
                     const std::string& description) {
  CLI::Option* o = kind->add_option(name, ids, description)->delimiter(',')->allow_extra_args(false);
  if (n > 0)
    o->expected(n)->type_name("ID");
  else
    o->type_name("ID,...");
  return o;
}

void add_unused_seed(CLI::App* kind) {
  kind->add_option_function<std::uint64_t>(
      "--seed",
      [name = kind->get_name()](std::uint64_t) {
        std::fprintf(stderr, "hexproof: note: %s has no randomness; --seed does not change its output\n", name.c_str());
      },
      "Accepted for uniform scripts; this kind has no randomness");
}

int write_generated(const std::string& output, const std::vector<std::string>& inputs, const std::string& input,
                    const std::function<HexMesh()>& make) {
  writable_format_from_name(output);
  refuse_outputs_over_inputs(inputs, {output});
  const HexMesh m = make_naming_input(input, make);
  write_mesh(m, output);
  std::fprintf(stderr, "hexproof: wrote %s (%zu vertices, %zu hexes)\n", output.c_str(), m.vertex_count(),
               m.hex_count());
  return 0;
}

void require_valid(const HexMesh& m, const char* what, const HexMesh* input) {
  const std::string failed = failed_checks(m);
  if (failed.empty()) return;
  if (input != nullptr) {
    const std::string input_failed = failed_checks(*input);
    if (!input_failed.empty()) {
      throw InvalidMeshError(std::string(what) + ": the input is not a valid mesh (" + input_failed +
                             "; see hexproof validate), so neither is the result");
    }
  }
  throw InvalidMeshError(std::string(what) + ": the result would not be a valid mesh (" + failed +
                         "); the shrink set probably touches the rest only along an edge or at a corner, "
                         "or its boundary has a saddle corner no straight-edged pillow can untangle");
}

}  // namespace hexproof::cli::generate
