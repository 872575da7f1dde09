#include "properties/fuzz.h"

// GCC 12 at -O3 reports a false -Wrestrict inside std::string's operator+ (GCC bug 105329).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wrestrict"
#endif

#include <unistd.h>

#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "properties/external_command.h"
#include "properties/fuzz_inputs.h"
#include "properties/mesh_recipe.h"
#include "reference/io/atomic_file.h"
#include "reference/io/mesh_io.h"
#include "reference/mesh/errors.h"
#include "reference/topology/topology.h"
#include "validators/validate.h"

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

}  // namespace

FuzzResult run_fuzz(const FuzzOptions& o) {
  fill_command(o.mesher, {}, {"in", "out"});
  const auto say = [&](const std::string& s) {
    if (o.progress) o.progress(s);
  };
  const std::string in_ext = !o.in_extension.empty() ? o.in_extension : o.input == FuzzInput::kHex ? ".mesh" : ".off";
  const fs::path work = fs::temp_directory_path() / ("hexproof-fuzz-" + std::to_string(getpid()));
  FuzzResult res;
  for (std::size_t i = 0; i < o.cases; ++i) {
    SplitMix64 rng(o.seed * 0x9E3779B97F4A7C15ull + i);
    fs::remove_all(work);
    fs::create_directories(work);
    const fs::path in = work / ("input" + in_ext), out = work / ("output" + o.out_extension), log = work / "mesher.log";
    std::string what;
    if (o.input == FuzzInput::kHex) {
      RecipeLimits limits;
      limits.scale = o.cases <= 1 ? 1.0 : 0.1 + 0.9 * static_cast<double>(i) / static_cast<double>(o.cases - 1);
      const MeshRecipe r = random_recipe(rng, limits);
      what = describe(r);
      write_mesh(build_mesh(r), in);
    } else {
      SurfaceRecipe r;
      TriangleSurface s;
      // A bump can fold a thin shape onto itself: draw again until CGAL finds it embedded.
      for (int attempt = 0; attempt < 20; ++attempt) {
        r = random_surface_recipe(rng);
        s = build_surface(r);
        if (surface_is_closed_and_embedded(s)) break;
      }
      what = describe(r);
      write_surface(s, in);
    }
    ++res.cases_run;
    const std::string cmd = fill_command(o.mesher, {{"in", in.string()}, {"out", out.string()}}, {"in", "out"});
    const CommandResult c = run_command(cmd, o.timeout_seconds, log);
    FuzzFinding f;
    f.case_index = i + 1;
    f.input = what;
    nlohmann::json report;
    if (c.timed_out) {
      f.kind = "timeout";
      f.details = c.status();
    } else if (!c.started) {
      f.kind = "exit";
      f.details = c.status();
    } else if (c.signal != 0) {
      f.kind = "signal";
      f.details = c.status();
    } else if (c.exit_code != 0) {
      f.kind = "exit";
      f.details = c.status();
    } else if (!fs::exists(out)) {
      f.kind = "no output";
      f.details = "exit 0 but no " + out.filename().string();
    } else {
      try {
        const ReadResult r = read_mesh(out);
        const Topology topo = Topology::build(r.mesh);
        const ValidationReport v = validate(r.mesh, topo);
        report = to_json(v);
        if (!v.valid()) {
          f.kind = "invalid mesh";
          f.details = failed_checks(v);
        } else if (r.mesh.hex_count() == 0) {
          f.kind = "invalid mesh";
          f.details = "the output has no hex";
        }
      } catch (const std::exception& e) {
        f.kind = "unreadable output";
        f.details = e.what();
      }
    }
    const std::string head = "case " + std::to_string(i + 1) + "/" + std::to_string(o.cases) + ": " + what + ": ";
    if (f.kind.empty()) {
      say(head + "valid output (" + c.status() + ", " + std::to_string(c.seconds).substr(0, 5) + " s)");
      continue;
    }
    say(head + "FINDING " + f.kind + ": " + f.details);
    f.dir = o.out_dir / ("case-" + std::to_string(i + 1));
    fs::create_directories(f.dir);
    fs::copy_file(in, f.dir / in.filename(), fs::copy_options::overwrite_existing);
    if (fs::exists(out)) fs::copy_file(out, f.dir / out.filename(), fs::copy_options::overwrite_existing);
    if (fs::exists(log)) fs::copy_file(log, f.dir / log.filename(), fs::copy_options::overwrite_existing);
    if (!report.is_null()) write_text(f.dir / "validation.json", report.dump(2) + "\n");
    std::ostringstream md;
    md << "# fuzz finding: " << f.kind << "\n\nCommand: `" << o.mesher << "`  \nSeed " << o.seed << ", case "
       << f.case_index << ".\n\nInput: `" << what << "` (`" << in.filename().string()
       << "`)\n\nThe tool: " << c.status() << "\n\n"
       << f.details << "\n\nFiles: the input, the tool's output (when it wrote one), "
       << "`mesher.log` (its stdout and stderr) and `validation.json` (the validator's report on the output, "
       << "as `hexproof validate --json` writes it).\n";
    write_text(f.dir / "README.md", md.str());
    res.findings.push_back(f);
  }
  std::error_code ec;
  fs::remove_all(work, ec);
  if (!res.findings.empty()) {
    fs::create_directories(o.out_dir);
    std::ostringstream tsv;
    tsv << "case\tkind\tinput\tdetails\n";
    for (const FuzzFinding& f : res.findings)
      tsv << f.case_index << "\t" << f.kind << "\t" << f.input << "\t" << f.details << "\n";
    write_text(o.out_dir / "findings.tsv", tsv.str());
  }
  return res;
}

}  // namespace hexproof::properties
