// hexproof.analyze and hexproof.validate: one run of the pipeline entry point (GIL released,
// Ctrl-C checked between stages), its JSON report as Python objects, and its per-element results
// as NumPy arrays.
#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include <cmath>
#include <exception>
#include <optional>
#include <utility>
#include <string>
#include <string_view>

#include "python/bindings.h"
#include "reference/analysis/analysis.h"
#include "reference/report/analysis_report.h"
#include "validators/validate.h"

using namespace hexproof::validators;

namespace hexproof::python {
namespace {

// The one place a C++ report becomes Python objects: serialised here, parsed by json.loads.
// A streaming writer that produces the text directly can replace the DOM without touching the
// Python side.
py::object to_python(const nlohmann::json& doc) {
  // Leaked on purpose: a static py::object would be released after the interpreter is gone.
  static const py::handle loads = py::object(py::module_::import("json").attr("loads")).release();
  return loads(py::str(doc.dump()));
}

AnalysisStage stage_from_name(const std::string& name) {
  if (name == "validation") return AnalysisStage::kValidation;
  if (name == "structure") return AnalysisStage::kStructure;
  if (name == "sheets") return AnalysisStage::kSheets;
  if (name == "dual_surfaces") return AnalysisStage::kDualSurfaces;
  if (name == "constraints") return AnalysisStage::kConstraints;
  throw py::value_error("unknown last_stage '" + name +
                        "' (expected validation, structure, sheets, dual_surfaces or constraints)");
}

// An int64 NumPy array of `n` x `columns` values get(i), with kNone (0xFFFFFFFF) as -1.
template <class Get>
py::array_t<std::int64_t> ids(std::size_t n, std::size_t columns, Get get) {
  py::array_t<std::int64_t> out({static_cast<py::ssize_t>(n), static_cast<py::ssize_t>(columns)});
  std::int64_t* p = out.mutable_data();
  for (std::size_t i = 0; i < n * columns; ++i) {
    const std::uint32_t v = get(i);
    p[i] = v == 0xFFFFFFFFu ? -1 : std::int64_t{v};
  }
  if (columns == 1) return out.reshape({static_cast<py::ssize_t>(n)});
  return out;
}

template <class Get>
py::array_t<bool> flags(std::size_t n, Get get) {
  py::array_t<bool> out(static_cast<py::ssize_t>(n));
  bool* p = out.mutable_data();
  for (std::size_t i = 0; i < n; ++i) p[i] = get(i);
  return out;
}

// Per-element results of every stage that was computed (docs/python.md lists them).
py::dict arrays(const Analysis& a) {
  const Topology& t = a.topology();
  const std::size_t nh = t.hex_count(), ne = t.edge_count(), nv = t.vertex_count();
  py::dict d;
  d["edges"] = ids(ne, 2, [&](std::size_t i) { return t.edge_vertices(EdgeId(std::uint32_t(i / 2)))[i % 2].value; });
  d["hex_edges"] = ids(nh, 12, [&](std::size_t i) { return t.hex_edges()[i]; });
  d["edge_valence"] = ids(ne, 1, [&](std::size_t e) { return t.edge_valence(EdgeId(std::uint32_t(e))); });
  if (a.has(AnalysisStage::kStructure)) {
    const SingularityGraph& s = a.singularities();
    const BaseComplex& b = a.base_complex();
    d["vertex_singular"] = flags(nv, [&](std::size_t v) { return s.vertex_singular(VertexId(std::uint32_t(v))); });
    d["edge_curve"] = ids(ne, 1, [&](std::size_t e) { return s.curve_of_edge(EdgeId(std::uint32_t(e))); });
    d["vertex_corner"] = flags(nv, [&](std::size_t v) { return b.vertex_is_corner(VertexId(std::uint32_t(v))); });
    d["edge_link"] = ids(ne, 1, [&](std::size_t e) { return b.link_of_edge(EdgeId(std::uint32_t(e))); });
    d["hex_component"] = ids(nh, 1, [&](std::size_t h) { return b.component_of_hex(HexId(std::uint32_t(h))); });
  }
  if (a.has(AnalysisStage::kSheets)) {
    const FineDual& f = a.fine_dual();
    d["edge_sheet"] = ids(ne, 1, [&](std::size_t e) { return f.sheet_of_edge(EdgeId(std::uint32_t(e))); });
    d["hex_sheet"] = ids(nh, 3, [&](std::size_t i) { return f.sheet_of_slot(HexId(std::uint32_t(i / 3)), int(i % 3)); });
    d["hex_chord"] = ids(nh, 3, [&](std::size_t i) { return f.chord_of_slot(HexId(std::uint32_t(i / 3)), int(i % 3)); });
  }
  return d;
}

// The progress callback run between stages: takes the GIL, lets Python see Ctrl-C (raising
// KeyboardInterrupt out of analyze) and calls the user's callback, if any. The "done" calls
// come from a stage's destructor, where nothing may be thrown: an error there is kept and
// raised at the next stage's start, or by run() when it was the last stage.
struct ProgressState {
  py::handle user;  // borrowed: run()'s argument keeps it alive; no refcount without the GIL
  std::exception_ptr pending;
};

std::function<void(std::string_view, bool)> progress_hook(ProgressState* state) {
  // Called only inside analyze(), while `state` lives in run()'s frame (the Analysis keeps a
  // copy of its options, but never calls the hook again).
  return [state](std::string_view stage, bool done) {
    py::gil_scoped_acquire gil;
    if (done) {
      try {
        if (!state->user.is_none()) state->user(std::string(stage), done);
      } catch (...) {
        if (!state->pending) state->pending = std::current_exception();
      }
      return;
    }
    if (state->pending) std::rethrow_exception(std::exchange(state->pending, nullptr));
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    if (!state->user.is_none()) state->user(std::string(stage), done);
  };
}

Analysis run(const HexMesh& mesh, const std::string& profile, const std::string& last_stage, double angle,
             bool use_feature_tags, unsigned threads, const py::object& progress) {
  AnalysisOptions o;
  try {
    o.profile = profile_from_name(profile);
  } catch (const std::invalid_argument& e) {
    throw py::value_error(e.what());
  }
  o.last_stage = stage_from_name(last_stage);
  if (!std::isfinite(angle) || angle < 0 || angle > 180) {
    throw py::value_error("angle must be a number of degrees in [0, 180]");
  }
  o.constraint_angle_deg = angle;
  o.use_feature_tags = use_feature_tags;
  o.threads = threads;
  ProgressState state{progress, nullptr};
  o.progress = progress_hook(&state);
  HexMesh copy = mesh;  // the Analysis owns its mesh; the Python Mesh stays usable
  std::optional<Analysis> result;
  {
    py::gil_scoped_release nogil;
    result.emplace(analyze(std::move(copy), o));
  }
  if (state.pending) std::rethrow_exception(state.pending);
  if (PyErr_CheckSignals() != 0) throw py::error_already_set();
  return std::move(*result);
}

}  // namespace

void bind_analysis(py::module_& m) {
  py::class_<Analysis>(m, "Analysis", "One run of hexproof's pipeline on a mesh")
      .def("report", [](const Analysis& a, bool lists) { return to_python(analysis_json(a, lists)); },
           py::arg("lists") = true, "The JSON report (hexproof analyze --json without file and format)")
      .def("summary", &analysis_summary, "The text hexproof analyze prints after its file: line")
      .def("arrays", &arrays, "Per-element results as NumPy arrays")
      .def_property_readonly("analysed", &Analysis::analysed)
      .def_property_readonly("refusal", &Analysis::refusal)
      .def_property_readonly("valid", [](const Analysis& a) { return a.validation().valid(); })
      .def("failed_checks", [](const Analysis& a) {
        std::vector<std::string> failed;
        for (const CheckResult& c : a.validation().checks) {
          if (c.failed()) failed.push_back(c.name);
        }
        return failed;
      });
  m.def("_analyze", &run, py::arg("mesh"), py::arg("profile"), py::arg("last_stage"), py::arg("angle"),
        py::arg("use_feature_tags"), py::arg("threads"), py::arg("progress"));
  m.def(
      "_validate",
      [](const HexMesh& mesh, bool geometry) {
        ValidationReport report;
        {
          py::gil_scoped_release nogil;
          const Topology topo = Topology::build(mesh);
          report = validate(mesh, topo, {.geometry = geometry, .progress = {}});
        }
        return to_python(to_json(report));
      },
      py::arg("mesh"), py::arg("geometry"));
  m.def("_raise_invalid", [](const std::string& message, std::vector<std::string> checks, py::object report) {
    throw InvalidMesh{message, std::move(checks), std::move(report)};
  });
}

}  // namespace hexproof::python
