// Sweep specs, rows, up-front checks and the parallel runner (see sweep.hpp).
#include "vaultgraph/engine/sweep.hpp"
#include "vaultgraph/engine/param_link.hpp"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <chrono>
#include <cmath>
#include <map>
#include <mutex>
#include <optional>
#include <random>

namespace vaultgraph {

using nlohmann::json;

namespace {

[[noreturn]] void fail(const std::string& message, const std::string& pointer = {}) {
  throw GraphError({makeDiagnostic(message, "", pointer)});
}

bool parseNumber(const std::string& s, double& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return end && *end == '\0' && std::isfinite(out);
}

std::vector<std::string> splitColon(const std::string& s) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    std::size_t c = s.find(':', start);
    parts.push_back(s.substr(start, c - start));
    if (c == std::string::npos) return parts;
    start = c + 1;
  }
}

/// Deterministic uniform numbers in [0, 1) on every platform (mt19937_64 is specified
/// exactly; the mapping to doubles is ours).
struct Uniform {
  explicit Uniform(std::uint64_t seed) : rng(seed) {}
  double operator()() { return double(rng() >> 11) * (1.0 / 9007199254740992.0); }
  std::mt19937_64 rng;
};

json sampleAxis(const SweepAxis& a, double u) {
  if (!a.isRange) {
    std::size_t k = std::min(a.values.size() - 1, std::size_t(u * double(a.values.size())));
    return a.values[k];
  }
  if (a.log) return std::exp(std::log(a.lo) + u * (std::log(a.hi) - std::log(a.lo)));
  return a.lo + u * (a.hi - a.lo);
}

/// `target` as (node index in spec, port index); throws GraphError.
std::pair<const NodeSpec*, int> resolveTarget(const GraphSpec& g, const std::string& target,
                                              const std::string& what) {
  PortRef ref;
  auto out = g.outputs.find(target);
  auto alias = g.portAliases.find(target);  // "INSTANCE.OUTPUT" of a sub-graph
  if (out != g.outputs.end()) {
    ref = out->second;
  } else if (alias != g.portAliases.end()) {
    ref = alias->second;
  } else {
    auto dot = target.find('.');
    if (dot == std::string::npos) {
      std::vector<std::string> names;
      for (const auto& [n, r] : g.outputs)
        names.push_back(n);
      fail(what + ": '" + target + "' is neither a graph output nor node.port" +
           didYouMean(target, names));
    }
    ref = {target.substr(0, dot), target.substr(dot + 1)};
  }
  const NodeSpec* n = g.findNode(ref.node);
  if (!n) {
    std::vector<std::string> ids;
    for (const NodeSpec& s : g.nodes)
      ids.push_back(s.id);
    fail(what + ": unknown node '" + ref.node + "'" + didYouMean(ref.node, ids));
  }
  for (std::size_t p = 0; p < n->type->outputs.size(); ++p)
    if (n->type->outputs[p].name == ref.port) return {n, int(p)};
  std::vector<std::string> ports;
  for (const PortSpec& p : n->type->outputs)
    ports.push_back(p.name);
  fail(what + ": " + n->type->name + " '" + n->id + "' has no output '" + ref.port + "'" +
       didYouMean(ref.port, ports));
}

/// Follows a dotted path ("summary.max", "residual.rms") into JSON.
const json* followPath(const json& v, const std::string& path) {
  const json* cur = &v;
  std::size_t start = 0;
  while (start <= path.size()) {
    std::size_t dot = path.find('.', start);
    std::string key = path.substr(start, dot - start);
    if (cur->is_object() && cur->contains(key))
      cur = &(*cur)[key];
    else if (cur->is_array() && !key.empty() &&
             key.find_first_not_of("0123456789") == std::string::npos &&
             std::stoul(key) < cur->size())
      cur = &(*cur)[std::stoul(key)];
    else
      return nullptr;
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return cur;
}

struct ResolvedMetric {
  std::string port;          ///< "node.port" to evaluate
  const MetricSpec* metric;  ///< published metric, or null
  std::string path;          ///< JSON path when not a published metric ("" = the value)
};

ResolvedMetric resolveMetric(const GraphSpec& g, const SweepMetric& m) {
  const std::string what = "metric '" + m.name + "'";
  auto [node, port] = resolveTarget(g, m.target, what);
  const PortSpec& ps = node->type->outputs[port];
  ResolvedMetric r{node->id + "." + ps.name, nullptr, ""};
  std::vector<std::string> published;
  std::string list;
  for (const MetricSpec& s : node->type->metrics)
    if (s.port == ps.name) {
      published.push_back(s.name);
      list += (list.empty() ? "" : ", ") + s.name;
    }
  if (m.field.empty()) {
    if (ps.type == "Number" || ps.type == "Integer") return r;
    fail(what + ": '" + m.target + "' is a " + ps.type +
         (list.empty() ? ", not a number: name a field with :FIELD"
                       : "; name one of its metrics with :NAME (" + list + ")"));
  }
  r.metric = node->type->findMetric(ps.name, m.field);
  if (r.metric) return r;
  if (ps.type == "Record") {
    r.path = m.field;
    return r;
  }
  fail(what + ": " + node->type->name + " publishes no metric '" + m.field + "' on '" + ps.name +
       "'" + didYouMean(m.field, published) + (list.empty() ? "" : "; its metrics are: " + list));
}

/// The metric as a JSON number: an integer for counts (published integer metrics, Integer
/// values, integers in records), else a double.
json metricValue(Graph& graph, const ResolvedMetric& m, const std::string& name) {
  ValuePtr v = graph.evaluate(m.port);
  if (m.metric) {
    const double x = m.metric->extract(*v);
    if (m.metric->integer && std::isfinite(x)) return static_cast<std::int64_t>(std::llround(x));
    return x;
  }
  json j = v->toJson();
  const json* x = m.path.empty() ? &j : followPath(j, m.path);
  if (!x || !x->is_number())
    throw std::runtime_error("metric '" + name + "': '" + m.path + "' is not a number in " +
                             m.port);
  if (x->is_number_integer()) return *x;
  return x->get<double>();
}

}  // namespace

SweepAxis parseAxis(const std::string& param, const std::string& spec, bool sampling) {
  SweepAxis a;
  a.param = param;
  a.spec = spec;
  const std::string what = "--vary " + param + "=" + spec;
  if (!spec.empty() && spec.front() == '[') {
    LocatedJson j = parseLocatedJson(spec, what);
    if (!j.syntaxOk || !j.value.is_array() || j.value.empty())
      fail(what + ": expected a non-empty JSON list, a:b:n or log:a:b:n");
    a.values.assign(j.value.begin(), j.value.end());
    return a;
  }
  std::vector<std::string> parts = splitColon(spec);
  if (!parts.empty() && parts[0] == "log") {
    a.log = true;
    parts.erase(parts.begin());
  }
  double lo = 0, hi = 0, n = 0;
  const bool range = parts.size() == 2 || parts.size() == 3;
  if (!range || !parseNumber(parts[0], lo) || !parseNumber(parts[1], hi))
    fail(what + ": expected a:b:n (linear), log:a:b:n (geometric) or a JSON list [v1, v2, ...]");
  if (a.log && (lo <= 0 || hi <= 0)) fail(what + ": a log range needs a > 0 and b > 0");
  if (parts.size() == 2) {
    if (!sampling) fail(what + ": a range a:b needs a count, a:b:n (or --samples to sample it)");
    a.isRange = true;
    a.lo = lo;
    a.hi = hi;
    return a;
  }
  if (!parseNumber(parts[2], n) || n < 1 || n != std::floor(n) || n > 1e7)
    fail(what + ": n must be a whole number >= 1");
  if (sampling) {  // a:b:n while sampling: sample the range, n is irrelevant
    a.isRange = true;
    a.lo = lo;
    a.hi = hi;
    return a;
  }
  const int count = int(n);
  for (int i = 0; i < count; ++i) {
    double t = count == 1 ? 0.0 : double(i) / (count - 1);
    double v =
        a.log ? std::exp(std::log(lo) + t * (std::log(hi) - std::log(lo))) : lo + t * (hi - lo);
    if (i == count - 1 && count > 1) v = hi;  // exact end point
    a.values.push_back(v);
  }
  bool integral = true;             // 1:5:5 gives integers (for integer params and tidy tables)
  for (const json& v : a.values) {  // within round-off of an integer (1:200:200 gives 14 + 2e-15)
    const double x = v.get<double>();
    integral &=
        std::fabs(x) < 1e15 && std::fabs(x - std::round(x)) <= 1e-9 * std::max(1.0, std::fabs(x));
  }
  if (integral)
    for (json& v : a.values)
      v = static_cast<std::int64_t>(std::llround(v.get<double>()));
  return a;
}

SweepMetric parseMetric(const std::string& text) {
  auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    fail("--metric " + text + ": expected NAME=node.port[:field]");
  SweepMetric m;
  m.name = text.substr(0, eq);
  std::string rest = text.substr(eq + 1);
  auto colon = rest.find(':');
  m.target = rest.substr(0, colon);
  if (colon != std::string::npos) m.field = rest.substr(colon + 1);
  for (char c : m.name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'))
      fail("--metric " + text + ": a metric name uses letters, digits, '_' and '-'");
  return m;
}

SweepSpec sweepFromGraph(const GraphSpec& graph) {
  SweepSpec s;
  const json& b = graph.sweep;
  if (b.is_null()) return s;
  auto err = [&](const std::string& ptr, const std::string& msg) {
    throw GraphError({Diagnostic{graph.source.locate(ptr), ptr, "", msg}});
  };
  if (!b.is_object()) err("/sweep", "\"sweep\" must be an object");
  for (auto it = b.begin(); it != b.end(); ++it) {
    static const std::vector<std::string> keys = {"vary",   "zip",  "samples",
                                                  "method", "seed", "metrics"};
    if (std::find(keys.begin(), keys.end(), it.key()) == keys.end())
      err("/sweep/" + it.key(),
          "unknown key '" + it.key() + "' in sweep" + didYouMean(it.key(), keys));
  }
  if (b.contains("zip")) {
    if (!b["zip"].is_boolean()) err("/sweep/zip", "zip must be true or false");
    s.zip = b["zip"];
  }
  if (b.contains("samples")) {
    if (!b["samples"].is_number_integer() || b["samples"].get<long long>() < 0)
      err("/sweep/samples", "samples must be a whole number >= 0");
    s.samples = b["samples"];
  }
  if (b.contains("method")) {
    if (b["method"] != "random" && b["method"] != "lhs")
      err("/sweep/method", "method must be \"random\" or \"lhs\"");
    s.method = b["method"];
  }
  if (b.contains("seed")) {
    if (!b["seed"].is_number_integer()) err("/sweep/seed", "seed must be an integer");
    s.seed = b["seed"];
  }
  if (b.contains("vary")) {
    if (!b["vary"].is_object()) err("/sweep/vary", "vary must be an object {\"node.param\": SPEC}");
    for (auto it = b["vary"].begin(); it != b["vary"].end(); ++it) {
      const std::string ptr = appendPointer("/sweep/vary", it.key());
      try {
        s.axes.push_back(parseAxis(
            it.key(), it.value().is_string() ? it.value().get<std::string>() : it.value().dump(),
            s.samples > 0));
      } catch (const GraphError& e) {
        err(ptr, e.diagnostics()[0].message);
      }
    }
  }
  if (b.contains("metrics")) {
    if (!b["metrics"].is_object())
      err("/sweep/metrics", "metrics must be an object {\"NAME\": \"node.port[:field]\"}");
    for (auto it = b["metrics"].begin(); it != b["metrics"].end(); ++it) {
      if (!it.value().is_string())
        err(appendPointer("/sweep/metrics", it.key()), "a metric is \"node.port[:field]\"");
      try {
        s.metrics.push_back(parseMetric(it.key() + "=" + it.value().get<std::string>()));
      } catch (const GraphError& e) {
        err(appendPointer("/sweep/metrics", it.key()), e.diagnostics()[0].message);
      }
    }
  }
  return s;
}

std::vector<SweepRow> sweepRows(const SweepSpec& spec) {
  std::vector<SweepRow> rows;
  const std::size_t d = spec.axes.size();
  if (d == 0) {
    rows.push_back({0, {}});  // a sweep of nothing is the graph once
    return rows;
  }
  if (spec.samples > 0) {
    if (spec.method != "random" && spec.method != "lhs")
      fail("--method must be random or lhs, found '" + spec.method + "'");
    Uniform u(spec.seed);
    std::vector<std::vector<std::size_t>> strata(d);
    if (spec.method == "lhs")
      for (std::size_t k = 0; k < d; ++k) {  // a seeded permutation of the strata per axis
        strata[k].resize(spec.samples);
        for (std::size_t i = 0; i < spec.samples; ++i)
          strata[k][i] = i;
        for (std::size_t i = spec.samples; i > 1; --i)
          std::swap(strata[k][i - 1], strata[k][std::size_t(u() * double(i))]);
      }
    for (std::size_t i = 0; i < spec.samples; ++i) {
      SweepRow r{i, {}};
      for (std::size_t k = 0; k < d; ++k) {
        double x = u();
        if (spec.method == "lhs") x = (double(strata[k][i]) + x) / double(spec.samples);
        r.values.push_back(sampleAxis(spec.axes[k], x));
      }
      rows.push_back(std::move(r));
    }
    return rows;
  }
  for (const SweepAxis& a : spec.axes)
    if (a.isRange) fail("--vary " + a.param + "=" + a.spec + ": a range needs --samples");
  if (spec.zip) {
    const std::size_t n = spec.axes[0].values.size();
    for (const SweepAxis& a : spec.axes)
      if (a.values.size() != n)
        fail("--zip needs lists of equal length: " + spec.axes[0].param + " has " +
             std::to_string(n) + " values, " + a.param + " has " + std::to_string(a.values.size()));
    for (std::size_t i = 0; i < n; ++i) {
      SweepRow r{i, {}};
      for (const SweepAxis& a : spec.axes)
        r.values.push_back(a.values[i]);
      rows.push_back(std::move(r));
    }
    return rows;
  }
  std::size_t total = 1;
  for (const SweepAxis& a : spec.axes) {
    total *= a.values.size();
    if (total > 100000000) fail("the cartesian product has more than 1e8 rows");
  }
  for (std::size_t i = 0; i < total; ++i) {  // first axis slowest
    SweepRow r{i, std::vector<json>(d)};
    std::size_t rest = i;
    for (std::size_t k = d; k-- > 0;) {
      r.values[k] = spec.axes[k].values[rest % spec.axes[k].values.size()];
      rest /= spec.axes[k].values.size();
    }
    rows.push_back(std::move(r));
  }
  return rows;
}

void checkSweep(const SweepSpec& spec, const GraphSpec& graph) {
  std::vector<Diagnostic> errors;
  for (const SweepAxis& a : spec.axes) {
    const std::string what = "--vary " + a.param + "=" + a.spec;
    const std::string param = graph.resolveParamAddress(a.param);  // sub-graph inputs too
    auto dot = param.find('.');
    const NodeSpec* n = dot == std::string::npos ? nullptr : graph.findNode(param.substr(0, dot));
    if (!n) {
      std::vector<std::string> ids;
      for (const NodeSpec& s : graph.nodes)
        ids.push_back(s.id);
      errors.push_back(
          makeDiagnostic(what + ": unknown node" + didYouMean(param.substr(0, dot), ids)));
      continue;
    }
    const ParamSpec* p = n->type->findParam(param.substr(dot + 1));
    if (!p) {
      std::vector<std::string> names;
      for (const ParamSpec& s : n->type->params)
        names.push_back(s.name);
      errors.push_back(makeDiagnostic(what + ": " + n->type->name + " has no param '" +
                                          param.substr(dot + 1) + "'" +
                                          didYouMean(param.substr(dot + 1), names),
                                      n->id));
      continue;
    }
    if (auto link = n->paramLinks.find(p->name); link != n->paramLinks.end()) {
      errors.push_back(
          makeDiagnostic(what + ": " + linkedParamSetMessage(p->name, link->second.str()), n->id));
      continue;
    }
    std::vector<json> probe = a.values;
    if (a.isRange) probe = {a.lo, a.hi};
    for (const json& v : probe) {
      std::string why;
      canonicalParam(*p, v, why);
      if (a.isRange && p->kind == ParamKind::Integer && !why.empty()) why.clear();  // rounded later
      if (!why.empty()) {
        errors.push_back(makeDiagnostic(
            what + ": value " + v.dump() + ": param '" + p->name + "' " + why, n->id));
        break;
      }
    }
  }
  std::set<std::string> names;
  for (const SweepMetric& m : spec.metrics) {
    if (!names.insert(m.name).second)
      errors.push_back(makeDiagnostic("metric '" + m.name + "' is defined twice"));
    try {
      resolveMetric(graph, m);
    } catch (const GraphError& e) {
      errors.insert(errors.end(), e.diagnostics().begin(), e.diagnostics().end());
    }
  }
  if (!errors.empty()) throw GraphError(errors);
}

std::vector<SweepRow> shardRows(const std::vector<SweepRow>& rows, std::size_t k, std::size_t n) {
  std::vector<SweepRow> out;
  for (const SweepRow& r : rows)
    if (r.index % n == k) out.push_back(r);
  return out;
}

SweepStats runSweep(const GraphSpec& graph, const Registry& registry, const SweepSpec& spec,
                    const std::vector<SweepRow>& rows, const SweepOptions& options) {
  checkSweep(spec, graph);
  std::vector<ResolvedMetric> metrics;
  for (const SweepMetric& m : spec.metrics)
    metrics.push_back(resolveMetric(graph, m));
  std::vector<const ParamSpec*> axisParams;
  for (const SweepAxis& a : spec.axes) {
    const std::string param = graph.resolveParamAddress(a.param);
    auto dot = param.find('.');
    axisParams.push_back(
        graph.findNode(param.substr(0, dot))->type->findParam(param.substr(dot + 1)));
  }
  // No per-node history here (Cache's history is for a studio's slider moves): a node on the
  // fastest axis is revisited on every pass of the slower ones, and must stay cached.
  GraphOptions graphOptions{
      options.cache ? options.cache : std::make_shared<Cache>(std::size_t(1) << 30, 0), {}};
  {
    // A node's key repeats across rows unless it depends on every varied param (cartesian
    // product), or on any of them (zip, samples: all params change together). Nodes whose
    // key never repeats are kept out of the shared cache (GraphOptions::transient).
    std::map<std::string, std::set<std::size_t>> depends;  // node -> axes it depends on
    for (std::size_t k = 0; k < spec.axes.size(); ++k)
      depends[spec.axes[k].param.substr(0, spec.axes[k].param.find('.'))].insert(k);
    for (const NodeSpec& n : graph.nodes)  // topological order: inputs first
      for (const PortRef* ref : n.links())
        for (std::size_t k : depends[ref->node])
          depends[n.id].insert(k);
    const bool together = spec.zip || spec.samples > 0;
    for (const auto& [id, axes] : depends)
      if (!axes.empty() && (together || axes.size() == spec.axes.size()))
        graphOptions.transient.insert(id);
  }

  std::mutex mutex;
  std::vector<std::optional<SweepResult>> done(rows.size());
  std::size_t next = 0, finished = 0;
  SweepStats stats;
  auto t0 = std::chrono::steady_clock::now();

  tbb::enumerable_thread_specific<std::unique_ptr<Graph>> graphs;
  auto runRow = [&](std::size_t i) {
    std::unique_ptr<Graph>& g = graphs.local();
    if (!g) g = std::make_unique<Graph>(graph, registry, graphOptions);
    const SweepRow& row = rows[i];
    SweepResult r;
    r.index = row.index;
    r.values = row.values;
    r.metrics.assign(metrics.size(), nullptr);
    auto start = std::chrono::steady_clock::now();
    try {
      for (std::size_t k = 0; k < spec.axes.size(); ++k) {
        json v = row.values[k];
        if (axisParams[k]->kind == ParamKind::Integer && v.is_number_float())
          v = std::llround(v.get<double>());  // sampled integers
        g->setParam(spec.axes[k].param, v);
      }
      for (std::size_t k = 0; k < metrics.size(); ++k)
        r.metrics[k] = metricValue(*g, metrics[k], spec.metrics[k].name);
    } catch (const DiagnosticError& e) {
      r.ok = false;
      r.error = e.diagnostics().empty() ? e.what() : e.diagnostics()[0].format();
    } catch (const std::exception& e) {
      r.ok = false;
      r.error = e.what();
    }
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::lock_guard<std::mutex> lock(mutex);
    done[i] = std::move(r);
    ++finished;
    if (!done[i]->ok) ++stats.failed;
    while (next < done.size() && done[next]) {  // deliver in row order
      if (options.onResult) options.onResult(*done[next]);
      done[next].reset();
      ++next;
    }
    if (options.progress) options.progress(finished, rows.size());
  };

  tbb::task_arena arena(std::max(1, options.jobs));
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, rows.size(), 1),
                      [&](const tbb::blocked_range<std::size_t>& range) {
                        for (std::size_t i = range.begin(); i != range.end(); ++i)
                          runRow(i);
                      });
  });

  for (const auto& g : graphs) {
    if (!g) continue;
    GraphStats s = g->stats();
    for (const auto& [id, n] : s.nodes) {
      NodeStats& total = stats.graph.nodes[id];
      total.evaluations += n.evaluations;
      total.cacheHits += n.cacheHits;
      total.failures += n.failures;
      total.seconds += n.seconds;
    }
    stats.graph.cache = s.cache;
  }
  stats.rows = rows.size();
  stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return stats;
}

}  // namespace vaultgraph
