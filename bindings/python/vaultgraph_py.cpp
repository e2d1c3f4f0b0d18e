// The Python module `vaultgraph` (pybind11): load a graph, set params, get outputs as Python
// objects with numeric lists as numpy arrays, statistics, metrics, exports and sweeps.
// Errors raise vaultgraph.GraphError / vaultgraph.EvaluationError carrying `.diagnostics`.
// See docs/python.md.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <cmath>

#include <vaultgraph/engine/graph_description.hpp>
#include <vaultgraph/engine/value_arrays.hpp>
#include <vaultgraph/vaultgraph.hpp>

namespace py = pybind11;
using nlohmann::json;
using namespace vaultgraph;

namespace {

py::object toPython(const json& j);

/// A JSON array of numbers (or of equal-length number arrays) as a numpy array; else None.
py::object asNumpy(const json& a) {
  if (a.empty()) return py::none();
  bool allNumbers = true, allInts = true, allBools = true;
  for (const json& x : a) {
    allNumbers &= x.is_number();
    allInts &= x.is_number_integer();
    allBools &= x.is_boolean();
  }
  if (allBools) {
    py::array_t<bool> out(py::ssize_t(a.size()));
    auto m = out.mutable_unchecked<1>();
    for (std::size_t i = 0; i < a.size(); ++i)
      m(py::ssize_t(i)) = a[i].get<bool>();
    return std::move(out);
  }
  if (allNumbers) {
    if (allInts) {
      py::array_t<std::int64_t> out(py::ssize_t(a.size()));
      auto m = out.mutable_unchecked<1>();
      for (std::size_t i = 0; i < a.size(); ++i)
        m(py::ssize_t(i)) = a[i].get<std::int64_t>();
      return std::move(out);
    }
    py::array_t<double> out(py::ssize_t(a.size()));
    auto m = out.mutable_unchecked<1>();
    for (std::size_t i = 0; i < a.size(); ++i)
      m(py::ssize_t(i)) = a[i].get<double>();
    return std::move(out);
  }
  // rows of equal length: a 2D array (vertices, faces, edges)
  const std::size_t cols = a[0].is_array() ? a[0].size() : 0;
  if (cols == 0) return py::none();
  bool ints = true;
  for (const json& row : a) {
    if (!row.is_array() || row.size() != cols) return py::none();
    for (const json& x : row) {
      if (!x.is_number() || x.is_boolean()) return py::none();
      ints &= x.is_number_integer();
    }
  }
  if (ints) {
    py::array_t<std::int64_t> out({py::ssize_t(a.size()), py::ssize_t(cols)});
    auto m = out.mutable_unchecked<2>();
    for (std::size_t i = 0; i < a.size(); ++i)
      for (std::size_t k = 0; k < cols; ++k)
        m(py::ssize_t(i), py::ssize_t(k)) = a[i][k].get<std::int64_t>();
    return std::move(out);
  }
  py::array_t<double> out({py::ssize_t(a.size()), py::ssize_t(cols)});
  auto m = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t k = 0; k < cols; ++k)
      m(py::ssize_t(i), py::ssize_t(k)) = a[i][k].get<double>();
  return std::move(out);
}

py::object toPython(const json& j) {
  switch (j.type()) {
    case json::value_t::null:
      return py::none();
    case json::value_t::boolean:
      return py::bool_(j.get<bool>());
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
      return py::int_(j.get<std::int64_t>());
    case json::value_t::number_float:
      return py::float_(j.get<double>());
    case json::value_t::string:
      return py::str(j.get<std::string>());
    case json::value_t::array: {
      py::object np = asNumpy(j);
      if (!np.is_none()) return np;
      py::list l;
      for (const json& x : j)
        l.append(toPython(x));
      return std::move(l);
    }
    case json::value_t::object: {
      py::dict d;
      for (auto it = j.begin(); it != j.end(); ++it)
        d[py::str(it.key())] = toPython(it.value());
      return std::move(d);
    }
    default:
      return py::none();
  }
}

/// A read-only numpy array over `a`, in place: its base object keeps `value` (and a copied
/// buffer, if any) alive for as long as Python holds the array.
py::array inPlace(const ValueArray& a, const ValuePtr& value) {
  py::dtype dtype = a.element == ValueArray::Element::float64 ? py::dtype::of<double>()
                    : a.element == ValueArray::Element::int32 ? py::dtype::of<std::int32_t>()
                                                              : py::dtype::of<bool>();
  std::vector<py::ssize_t> shape(a.shape.begin(), a.shape.end()), strides(shape.size());
  py::ssize_t stride = dtype.itemsize();
  for (std::size_t k = shape.size(); k-- > 0;) {
    strides[k] = stride;
    stride *= shape[k];
  }
  using Keep = std::pair<ValuePtr, std::shared_ptr<const void>>;
  py::capsule base(new Keep(value, a.owned), [](void* p) { delete static_cast<Keep*>(p); });
  static const double kNoData = 0;  // numpy wants a pointer even for 0 elements
  py::array out(dtype, shape, strides, a.data ? a.data : &kNoData, base);
  out.attr("setflags")(py::arg("write") = false);
  return out;
}

/// A value as Python data: array members in place (ArrayValue), the rest through JSON.
py::object valueToPython(const ValuePtr& v) {
  const auto* arrays = dynamic_cast<const ArrayValue*>(v.get());
  if (!arrays) return toPython(v->toJson());
  py::dict d(toPython(arrays->nonArrayJson()));
  for (const ValueArray& a : arrays->arrays())
    d[py::str(a.name)] = inPlace(a, v);
  return std::move(d);
}

json fromPython(const py::handle& o) {
  if (o.is_none()) return nullptr;
  if (py::isinstance<py::bool_>(o)) return o.cast<bool>();
  if (py::isinstance<py::int_>(o)) return o.cast<std::int64_t>();
  if (py::isinstance<py::float_>(o)) return o.cast<double>();
  if (py::isinstance<py::str>(o)) return o.cast<std::string>();
  if (py::hasattr(o, "tolist") && !py::isinstance<py::list>(o))
    return fromPython(o.attr("tolist")());
  if (py::isinstance<py::dict>(o)) {
    json j = json::object();
    for (auto [k, v] : o.cast<py::dict>())
      j[py::str(k).cast<std::string>()] = fromPython(v);
    return j;
  }
  if (py::isinstance<py::sequence>(o)) {
    json j = json::array();
    for (py::handle x : o.cast<py::sequence>())
      j.push_back(fromPython(x));
    return j;
  }
  throw py::type_error("cannot convert " + py::str(o.get_type()).cast<std::string>() + " to JSON");
}

py::list diagnosticsList(const std::vector<Diagnostic>& ds) {
  py::list l;
  for (const Diagnostic& d : ds)
    l.append(toPython(d.toJson()));
  return l;
}

py::object graphErrorType, evaluationErrorType;

[[noreturn]] void raise(const py::object& type, const DiagnosticError& e) {
  py::object err = type(e.what());
  err.attr("diagnostics") = diagnosticsList(e.diagnostics());
  PyErr_SetObject(type.ptr(), err.ptr());
  throw py::error_already_set();
}

template <class F>
auto translate(F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const GraphError& e) {
    raise(graphErrorType, e);
  } catch (const EvaluationError& e) {
    raise(evaluationErrorType, e);
  }
}

py::list pySweep(const std::string& path, const py::dict& vary, const py::dict& metrics, bool zip,
                 std::size_t samples, const std::string& method, std::uint64_t seed, int jobs) {
  return translate([&] {
    GraphSpec spec = loadGraphFile(path, builtinRegistry());
    SweepSpec s = sweepFromGraph(spec);
    s.zip = s.zip || zip;
    if (samples) s.samples = samples;
    if (!method.empty()) s.method = method;
    if (seed) s.seed = seed;
    for (auto [k, v] : vary) {
      const std::string param = py::str(k).cast<std::string>();
      const std::string text =
          py::isinstance<py::str>(v) ? v.cast<std::string>() : fromPython(v).dump();
      s.axes.push_back(parseAxis(param, text, s.samples > 0));
    }
    for (auto [k, v] : metrics)
      s.metrics.push_back(
          parseMetric(py::str(k).cast<std::string>() + "=" + py::str(v).cast<std::string>()));
    checkSweep(s, spec);
    std::vector<SweepResult> results;
    SweepOptions o;
    o.jobs = jobs;
    o.onResult = [&](const SweepResult& r) { results.push_back(r); };
    {
      py::gil_scoped_release release;
      vaultgraph::runSweep(spec, builtinRegistry(), s, sweepRows(s), o);
    }
    py::list rows;
    for (const SweepResult& r : results) {
      py::dict row, params, ms;
      for (std::size_t k = 0; k < s.axes.size(); ++k)
        params[py::str(s.axes[k].param)] = toPython(r.values[k]);
      for (std::size_t k = 0; k < s.metrics.size(); ++k)
        ms[py::str(s.metrics[k].name)] = toPython(r.metrics[k]);
      row["index"] = r.index;
      row["params"] = params;
      row["metrics"] = ms;
      row["status"] = r.ok ? "ok" : "error";
      row["error"] = r.error;
      row["seconds"] = r.seconds;
      rows.append(row);
    }
    return rows;
  });
}

}  // namespace

PYBIND11_MODULE(vaultgraph, m) {
  m.doc() = "vaultgraph: node graphs for self-supporting masonry surfaces";
  m.attr("__version__") = version();
  py::object base = py::module_::import("builtins").attr("Exception");
  py::object error = py::reinterpret_borrow<py::object>(PyErr_NewExceptionWithDoc(
      "vaultgraph.Error", "A vaultgraph error; .diagnostics lists where.", base.ptr(), nullptr));
  graphErrorType = py::reinterpret_borrow<py::object>(PyErr_NewExceptionWithDoc(
      "vaultgraph.GraphError", "An invalid graph, param, name or value.", error.ptr(), nullptr));
  evaluationErrorType = py::reinterpret_borrow<py::object>(
      PyErr_NewExceptionWithDoc("vaultgraph.EvaluationError",
                                "A node failed while evaluating an output.", error.ptr(), nullptr));
  m.attr("Error") = error;
  m.attr("GraphError") = graphErrorType;
  m.attr("EvaluationError") = evaluationErrorType;

  py::class_<Graph>(m, "Graph",
                    "A live graph: set params, get outputs; unchanged parts stay cached.")
      .def(
          "set",
          [](Graph& g, const std::string& a, const py::object& v) {
            translate([&] { g.setParam(a, fromPython(v)); });
          },
          py::arg("param"), py::arg("value"), "Set 'node.param' (None resets to the default).")
      .def(
          "param",
          [](const Graph& g, const std::string& a) {
            return translate([&] { return toPython(g.param(a)); });
          },
          py::arg("param"))
      .def(
          "get",
          [](Graph& g, const std::string& o) {
            return translate([&] {
              ValuePtr v;
              {
                py::gil_scoped_release release;
                v = g.evaluate(o);
              }
              return valueToPython(v);
            });
          },
          py::arg("output"),
          "A graph output or 'node.port' as Python data (numpy arrays; a network's or "
          "triangulation's arrays are read-only views into the value, not copies).")
      .def(
          "metric",
          [](Graph& g, const std::string& o, const std::string& name) {
            return translate([&] {
              const MetricValue m = graphMetric(g, o, name);
              if (m.integer && std::isfinite(m.value))
                return py::object(py::int_(static_cast<long long>(std::llround(m.value))));
              return py::object(py::float_(m.value));
            });
          },
          py::arg("output"), py::arg("metric"), "A metric the producing node publishes.")
      .def(
          "export",
          [](Graph& g, const std::string& o, const std::string& ext) {
            return translate([&] {
              const ValuePtr v = g.evaluate(o);  // alive while its exports render
              for (ValueExport& e : v->exports())
                if (e.extension == ext) return py::bytes(e.bytes());
              throw GraphError({makeDiagnostic("output '" + o + "' has no ." + ext + " export")});
            });
          },
          py::arg("output"), py::arg("extension"), "Another file format (obj, ply, svg) as bytes.")
      .def(
          "describe", [](const Graph& g) { return toPython(describeGraph(g)); },
          "Every settable param (address, kind, value, default, min/max/choices, doc, "
          "value_node) and every graph output (name, port, type): what a UI needs.")
      .def_property_readonly("outputs", &Graph::outputNames)
      .def("stats", [](const Graph& g) { return toPython(g.stats().toJson()); })
      .def("reload", [](Graph& g) { translate([&] { g.reload(); }); });

  m.def(
      "load", [](const std::string& path) { return translate([&] { return load(path); }); },
      py::arg("path"), "Load and validate a graph file.");
  m.def(
      "loads",
      [](const std::string& text, const std::string& name) {
        return translate([&] { return loadString(text, name); });
      },
      py::arg("text"), py::arg("name") = "<string>", "Load a graph from JSON text.");
  m.def("sweep", &pySweep, py::arg("path"), py::arg("vary") = py::dict(),
        py::arg("metrics") = py::dict(), py::arg("zip") = false, py::arg("samples") = 0,
        py::arg("method") = "", py::arg("seed") = 0, py::arg("jobs") = 1,
        "Run a sweep; rows as dicts {index, params, metrics, status, error, seconds}.");
  m.def(
      "configure_process_memory",
      [] {
        const ProcessMemoryReport r = configureProcessMemory();
        py::dict d;
        d["malloc_tuned"] = r.mallocTuned;
        d["huge_page_bytes"] = r.hugePageBytes;
        d["note"] = r.note;
        return d;
      },
      "Process-wide: keep freed memory and use transparent huge pages (call once, early; "
      "changes malloc for the whole interpreter).");
  m.def(
      "nodes",
      [] {
        py::list l;
        for (const NodeType* t : builtinRegistry().types())
          l.append(toPython(nodeTypeJson(*t)));
        return l;
      },
      "The node reference.");
}
