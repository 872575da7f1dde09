#include "properties/fuzz.h"

#include <unistd.h>

#include <fstream>
#include <functional>
#include <optional>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "properties/external_command.h"
#include "properties/fuzz_inputs.h"
#include "properties/mesh_recipe.h"
#include "properties/mesh_shrink.h"
#include "reference/io/atomic_file.h"
#include "reference/io/mesh_io.h"
#include "reference/mesh/errors.h"
#include "reference/topology/topology.h"
#include "validators/cause_checks.h"
#include "validators/validate.h"

using namespace hexproof::generators;

using namespace hexproof::validators;

namespace hexproof::properties {
namespace fs = std::filesystem;
namespace {

void write_text(const fs::path& p, const std::string& text) { io::write_file_atomically(p, text); }

std::string failed_checks(const ValidationReport& r) {
  std::string s;
  for (const CheckResult& c : r.checks) {
    if (!c.failed()) continue;
    if (!s.empty()) s += ", ";
    s += c.name;
    s += " (";
    s += std::to_string(c.count);
    s += ")";
  }
  return s;
}

// One run of the tool on one input, in its own folder.
struct Attempt {
  std::string kind, details;  // kind empty: a valid output
  std::set<std::string> failed;
  nlohmann::json report;
  CommandResult command;
  fs::path dir, in, out, log;
};

using InputWriter = std::function<void(const fs::path&)>;

// What the tool was given, for the checks that compare its output with its input.
struct InputShape {
  std::vector<double> coords;    // the input's points
  const HexMesh* hex = nullptr;  // the input mesh, for --input hex
};

// The cause checks' warnings that fired, as "; likely causes: name (count), ...".
std::string causes(const ValidationReport& v) {
  std::string s;
  for (const char* name : {"coincident_vertices", "vertex_far_outside_input", "boundary_vertex_off_input_boundary"}) {
    const CheckResult* c = v.find(name);
    if (!c || c->count == 0) continue;
    s += (s.empty() ? "; likely causes: " : ", ") + c->name + " (" + std::to_string(c->count) + ")";
  }
  return s;
}

// Reads the tool's output and validates it: what kind of finding it is, if any.
void judge_output(Attempt& a, const InputShape& input) {
  if (!fs::exists(a.out)) {
    a.kind = "no output";
    a.details = "exit 0 but no " + a.out.filename().string();
    return;
  }
  if (fs::file_size(a.out) == 0) {
    a.kind = "empty output";
    a.details = a.out.filename().string() + " is empty (0 bytes)";
    return;
  }
  try {
    const ReadResult r = read_mesh(a.out);
    if (r.mesh.hex_count() == 0) {
      a.kind = "empty output";
      a.details = "the output has no hex (" + std::to_string(r.mesh.vertex_count()) + " vertices)";
      return;
    }
    const Topology topo = Topology::build(r.mesh);
    ValidationReport v = validate(r.mesh, topo);
    v.checks.push_back(far_outside_check(r.mesh, bounding_box(input.coords)));
    if (input.hex) v.checks.push_back(moved_boundary_check(r.mesh, topo, *input.hex, Topology::build(*input.hex)));
    a.report = to_json(v);
    if (!v.valid()) {
      a.kind = "invalid mesh";
      a.details = failed_checks(v) + causes(v);
      for (const CheckResult& c : v.checks)
        if (c.failed()) a.failed.insert(c.name);
    }
  } catch (const std::exception& e) {
    // A file with no hex section at all (Gmsh's empty mesh) is empty rather than unreadable.
    const bool no_hex = std::string(e.what()).find("no Hexahedra") != std::string::npos;
    a.kind = no_hex ? "empty output" : "unreadable output";
    a.details = no_hex ? "the output has no hex (" + std::string(e.what()) + ")" : e.what();
  }
}

Attempt attempt(const FuzzOptions& o, const fs::path& dir, const std::string& in_ext, const InputWriter& write_input,
                const InputShape& input) {
  Attempt a;
  a.dir = dir;
  fs::remove_all(dir);
  fs::create_directories(dir);
  a.in = dir / ("input" + in_ext);
  a.out = dir / ("output" + o.out_extension);
  a.log = dir / "mesher.log";
  write_input(a.in);
  const std::string cmd = fill_command(o.mesher, {{"in", a.in.string()}, {"out", a.out.string()}}, {"in", "out"});
  a.command = run_command(cmd, o.timeout_seconds, a.log);
  const CommandResult& c = a.command;
  if (c.timed_out) {
    a.kind = "timeout";
  } else if (c.started && c.signal != 0) {
    a.kind = "signal";
  } else if (!c.succeeded()) {
    a.kind = "exit";
  } else {
    judge_output(a, input);
    return a;
  }
  a.details = c.status();
  return a;
}

// The same finding: the same kind, the same status for a crash or an exit, and a failed check in
// common for an invalid mesh.
bool same_finding(const Attempt& a, const Attempt& target) {
  if (a.kind != target.kind) return false;
  if (a.kind == "signal" || a.kind == "exit") return a.details == target.details;
  if (a.kind != "invalid mesh") return true;
  for (const std::string& c : a.failed)
    if (target.failed.count(c)) return true;
  return false;
}

// Shrinking state: the best attempt so far lives in `best_dir`; candidates run in `try_dir`.
struct Shrinker {
  const FuzzOptions& o;
  std::string in_ext;
  Attempt target;
  fs::path best_dir, try_dir;
  std::size_t runs = 0, steps = 0;

  bool budget_left() const { return runs < o.max_shrink_runs; }
  bool keeps_failing(const InputWriter& write_input, const InputShape& input) {
    ++runs;
    Attempt a = attempt(o, try_dir, in_ext, write_input, input);
    if (!same_finding(a, target)) return false;
    fs::remove_all(best_dir);
    fs::rename(try_dir, best_dir);
    a.dir = best_dir;
    a.in = best_dir / a.in.filename();
    a.out = best_dir / a.out.filename();
    a.log = best_dir / a.log.filename();
    target_kept = std::move(a);
    ++steps;
    return true;
  }
  std::optional<Attempt> target_kept;
};

struct FuzzInputState {
  MeshRecipe recipe;
  SurfaceRecipe surface;
  std::string description;
  std::size_t hexes_dropped = 0;
};

void shrink_hex_input(Shrinker& sh, FuzzInputState& in) {
  for (bool progressed = true; progressed && sh.budget_left();) {
    progressed = false;
    for (const MeshRecipe& c : simpler_recipes(in.recipe)) {
      if (!sh.budget_left()) break;
      const HexMesh m = build_mesh(c);
      if (!sh.keeps_failing([&](const fs::path& p) { write_mesh(m, p); }, {m.coords, &m})) continue;
      in.recipe = c;
      progressed = true;
      break;
    }
  }
  in.description = describe(in.recipe);
  if (!sh.budget_left()) return;
  const HexMesh mesh = build_mesh(in.recipe);
  const HexShrinkResult r = shrink_hexes(
      mesh,
      [&](const HexMesh& m) {
        return sh.keeps_failing([&](const fs::path& p) { write_mesh(m, p); }, {m.coords, &m});
      },
      sh.o.max_shrink_runs - sh.runs);
  if (r.dropped == 0) return;
  in.hexes_dropped = r.dropped;
  in.description += ", " + std::to_string(r.dropped) + " of its " + std::to_string(mesh.hex_count()) + " hexes dropped";
}

void shrink_surface_input(Shrinker& sh, FuzzInputState& in) {
  for (bool progressed = true; progressed && sh.budget_left();) {
    progressed = false;
    for (const SurfaceRecipe& c : coarser_surfaces(in.surface)) {
      if (!sh.budget_left()) break;
      const TriangleSurface s = build_surface(c);
      if (!surface_is_closed_and_embedded(s)) continue;
      if (!sh.keeps_failing([&](const fs::path& p) { write_surface(s, p); }, {s.points, nullptr})) continue;
      in.surface = c;
      progressed = true;
      break;
    }
  }
  in.description = describe(in.surface);
}

void write_finding(const FuzzOptions& o, const FuzzFinding& f, const Attempt& a) {
  fs::create_directories(f.dir);
  for (const fs::path& p : {a.in, a.out, a.log})
    if (fs::exists(p)) io::copy_file_atomically(p, f.dir / p.filename());
  if (!a.report.is_null()) write_text(f.dir / "validation.json", a.report.dump(2) + "\n");
  std::ostringstream md;
  md << "# fuzz finding: " << f.kind << "\n\nCommand: `" << o.mesher << "`  \nSeed " << o.seed << ", case "
     << f.case_index << ".\n\nInput: `" << f.input << "`";
  if (f.shrunk_input != f.input) md << ", shrunk in " << f.shrink_steps << " step(s) to `" << f.shrunk_input << "`";
  md << " (`" << a.in.filename().string() << "`)\n\nThe tool: " << a.command.status() << "\n\n"
     << f.details << "\n\nFiles: the input, the tool's output (when it wrote one), "
     << "`mesher.log` (its stdout and stderr) and `validation.json` (the validator's report on the output, "
     << "as `hexproof validate --json` writes it).\n";
  write_text(f.dir / "README.md", md.str());
}

}  // namespace

FuzzResult run_fuzz(const FuzzOptions& o) {
  fill_command(o.mesher, {}, {"in", "out"});
  const auto say = [&](const std::string& s) {
    if (o.progress) o.progress(s);
  };
  const std::string in_ext = !o.in_extension.empty() ? o.in_extension : o.input == FuzzInput::kHex ? ".mesh" : ".stl";
  const fs::path work = fs::temp_directory_path() / ("hexproof-fuzz-" + std::to_string(getpid()));
  FuzzResult res;
  for (std::size_t i = 0; i < o.cases; ++i) {
    SplitMix64 rng(o.seed * 0x9E3779B97F4A7C15ull + i);
    FuzzInputState input;
    InputWriter writer;
    HexMesh hex_input;
    InputShape shape;
    if (o.input == FuzzInput::kHex) {
      RecipeLimits limits;
      limits.scale = o.cases <= 1 ? 1.0 : 0.1 + 0.9 * static_cast<double>(i) / static_cast<double>(o.cases - 1);
      input.recipe = random_recipe(rng, limits);
      input.description = describe(input.recipe);
      hex_input = build_mesh(input.recipe);
      shape = {hex_input.coords, &hex_input};
      writer = [&](const fs::path& p) { write_mesh(hex_input, p); };
    } else {
      TriangleSurface s;
      // A bump can fold a thin shape onto itself: draw again until CGAL finds it embedded.
      for (int tries = 0; tries < 20; ++tries) {
        input.surface = random_surface_recipe(rng);
        s = build_surface(input.surface);
        if (surface_is_closed_and_embedded(s)) break;
      }
      input.description = describe(input.surface);
      shape.coords = s.points;
      writer = [s](const fs::path& p) { write_surface(s, p); };
    }
    ++res.cases_run;
    const Attempt first = attempt(o, work / "case", in_ext, writer, shape);
    const std::string head =
        "case " + std::to_string(i + 1) + "/" + std::to_string(o.cases) + ": " + input.description + ": ";
    if (first.kind.empty()) {
      say(head + "valid output (" + first.command.status() + ", " + std::to_string(first.command.seconds).substr(0, 5) +
          " s)");
      continue;
    }
    say(head + "FINDING " + first.kind + ": " + first.details);
    FuzzFinding f;
    f.case_index = i + 1;
    f.input = input.description;
    Shrinker sh{o, in_ext, first, work / "best", work / "try", 0, 0, std::nullopt};
    if (o.input == FuzzInput::kHex) {
      shrink_hex_input(sh, input);
    } else {
      shrink_surface_input(sh, input);
    }
    const Attempt& kept = sh.target_kept ? *sh.target_kept : first;
    f.kind = kept.kind;
    f.details = kept.details;
    f.shrunk_input = input.description;
    f.shrink_steps = sh.steps;
    if (sh.steps) say("  shrunk to " + input.description + ": " + kept.details);
    f.dir = o.out_dir / ("case-" + std::to_string(i + 1));
    write_finding(o, f, kept);
    res.findings.push_back(f);
  }
  std::error_code ec;
  fs::remove_all(work, ec);
  if (!res.findings.empty()) {
    fs::create_directories(o.out_dir);
    std::ostringstream tsv;
    tsv << "case\tkind\tinput\tshrunk input\tdetails\n";
    for (const FuzzFinding& f : res.findings)
      tsv << f.case_index << "\t" << f.kind << "\t" << f.input << "\t" << f.shrunk_input << "\t" << f.details << "\n";
    write_text(o.out_dir / "findings.tsv", tsv.str());
  }
  return res;
}

}  // namespace hexproof::properties
