// The evaluator: demand-driven, cached by key, with early cut-off (see graph.hpp for the
// worked example). The passes are iterative, so a 10,000-node chain needs no deep stack.
#include "vaultgraph/engine/graph.hpp"
#include "vaultgraph/engine/param_link.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unordered_map>

namespace vaultgraph {

namespace {

struct RuntimeNode {
  const NodeSpec* spec = nullptr;
  /// Per declared input, then per linked param (NodeSpec::paramLinks order): the upstream
  /// node index (-1 = unconnected input) and output port index. Both kinds enter the key.
  std::vector<int> inputNode;
  std::vector<int> inputPort;
  std::size_t declaredInputs = 0;              ///< inputNode[k] for k >= this drive a param
  std::vector<std::string> moreInputNames;     ///< NodeType::moreInputs, after the declared
  std::vector<const ParamSpec*> linkedParams;  ///< the params driven, in that order
  bool linksPath = false;                      ///< a linked Path param: its file enters the key
  std::vector<int> consumers;                  ///< nodes that read any of our outputs (unique)
  Hash64 typeHash = 0;                         ///< hash of type name and version
  Hash64 paramsHash = 0;                       ///< hash of the canonical params
  bool dirty = true;                           ///< key and outHashes must be recomputed
  NodeKey key = 0;
  std::vector<Hash64> outHashes;
  bool failed = false;
  bool cancelled = false;           ///< failed because the evaluation was cancelled
  std::vector<Diagnostic> failure;  ///< why, when failed (root cause first)
  bool transient = false;  ///< results kept in `memo` (latest only), not in the shared cache
  bool hasMemo = false;
  NodeKey memoKey = 0;
  std::vector<ValuePtr> memo;
  std::vector<Hash64> memoHashes;
  NodeStats* stats = nullptr;  ///< this node's entry in Graph::Impl::stats
};

Hash64 hashText(const std::string& s) {
  return hashBytes(s.data(), s.size());
}

int portIndex(const std::vector<PortSpec>& ports, const std::string& name) {
  for (std::size_t i = 0; i < ports.size(); ++i)
    if (ports[i].name == name) return int(i);
  return -1;
}

}  // namespace

nlohmann::json GraphStats::toJson() const {
  nlohmann::json j;
  j["nodes"] = nlohmann::json::object();
  for (const auto& [id, s] : nodes) {
    j["nodes"][id] = {{"evaluations", s.evaluations},
                      {"cache_hits", s.cacheHits},
                      {"failures", s.failures},
                      {"seconds", s.seconds}};
    if (!s.notes.empty()) j["nodes"][id]["notes"] = s.notes;
  }
  j["cache"] = {{"entries", cache.entries},
                {"bytes", cache.bytes},
                {"budget_bytes", cache.budgetBytes},
                {"evictions", cache.evictions},
                {"history", cache.history}};
  return j;
}

struct Graph::Impl {
  const Registry* registry = nullptr;
  GraphSpec spec;
  std::shared_ptr<Cache> cache;
  std::set<std::string> transient;  ///< GraphOptions::transient
  std::vector<RuntimeNode> nodes;   ///< same order as spec.nodes: topological
  std::unordered_map<std::string, int> index;
  std::map<std::string, NodeStats> stats;
  ProgressHandler progress;
  std::atomic<bool> cancelFlag{false};
  /// Values fetched or computed during the current pull, so that eviction while the pull
  /// runs cannot lose an input that a later compute needs.
  std::unordered_map<int, std::vector<ValuePtr>> pinned;
  bool anyCancelled = false;

  /// A cancelled compute is no result: those nodes are evaluated again next time.
  void forgetCancelled() {
    if (!anyCancelled) return;
    for (RuntimeNode& n : nodes)
      if (n.cancelled) {
        n.cancelled = false;
        n.failed = false;
        n.dirty = true;
      }
    anyCancelled = false;
  }

  void build(GraphSpec newSpec) {
    spec = std::move(newSpec);
    nodes.assign(spec.nodes.size(), {});
    index.clear();
    for (std::size_t i = 0; i < spec.nodes.size(); ++i)
      index[spec.nodes[i].id] = int(i);
    std::map<std::string, NodeStats> kept;
    for (std::size_t i = 0; i < spec.nodes.size(); ++i) {
      const NodeSpec& ns = spec.nodes[i];
      RuntimeNode& rn = nodes[i];
      rn.spec = &ns;
      rn.transient = transient.count(ns.id) != 0;
      rn.typeHash = hashText(ns.type->name + '\0' + std::to_string(ns.type->version));
      rn.paramsHash = paramsHash(ns);
      auto link = [&](const PortRef& ref) {
        int up = index.at(ref.node);
        rn.inputNode.push_back(up);
        rn.inputPort.push_back(portIndex(spec.nodes[up].type->outputs, ref.port));
        auto& cs = nodes[up].consumers;
        if (std::find(cs.begin(), cs.end(), int(i)) == cs.end()) cs.push_back(int(i));
      };
      for (const PortSpec& in : ns.type->inputs) {
        auto it = ns.inputs.find(in.name);
        if (it == ns.inputs.end()) {
          rn.inputNode.push_back(-1);
          rn.inputPort.push_back(-1);
          continue;
        }
        link(it->second);
      }
      for (const auto& [name, ref] : ns.inputs)
        if (!ns.type->findInput(name)) {
          rn.moreInputNames.push_back(name);
          link(ref);
        }
      rn.declaredInputs = rn.inputNode.size();
      for (const auto& [name, ref] : ns.paramLinks) {
        link(ref);
        rn.linkedParams.push_back(ns.type->findParam(name));
        rn.linksPath = rn.linksPath || rn.linkedParams.back()->kind == ParamKind::Path;
      }
      kept[ns.id] = stats[ns.id];
    }
    stats = std::move(kept);
    for (RuntimeNode& rn : nodes)
      rn.stats = &stats.at(rn.spec->id);
  }

  /// Hash of the canonical params, the names of the linked params (their values enter the
  /// key as input hashes) and the bytes of every file a Path param names.
  Hash64 paramsHash(const NodeSpec& ns) const {
    Hasher h;
    h.add(ns.params.dump());
    for (const auto& [name, ref] : ns.paramLinks)
      h.add("linked param").add(name);
    for (const ParamSpec& ps : ns.type->params) {
      if (ps.kind != ParamKind::Path) continue;
      auto it = ns.params.find(ps.name);
      if (it == ns.params.end()) continue;
      std::ifstream in(resolveGraphPath(spec.baseDirOf(ns), it->get<std::string>()),
                       std::ios::binary);
      std::ostringstream bytes;
      bytes << in.rdbuf();
      h.add(ps.name).add(bytes.str());
    }
    return h.digest();
  }

  void markDirty(int start) {
    std::vector<int> todo{start};
    while (!todo.empty()) {
      int i = todo.back();
      todo.pop_back();
      RuntimeNode& n = nodes[i];
      if (n.dirty && i != start) continue;
      n.dirty = true;
      for (int c : n.consumers)
        if (!nodes[c].dirty) todo.push_back(c);
    }
  }

  NodeKey computeKey(const RuntimeNode& n) const {
    std::vector<Hash64> words;
    words.reserve(3 + 2 * n.inputNode.size());
    words.push_back(n.typeHash);
    words.push_back(n.paramsHash);
    words.push_back(n.inputNode.size());
    for (std::size_t k = 0; k < n.inputNode.size(); ++k) {
      if (n.inputNode[k] < 0) {
        words.push_back(0);
        continue;
      }
      words.push_back(1);
      words.push_back(nodes[n.inputNode[k]].outHashes[n.inputPort[k]]);
    }
    return hashBytes(words.data(), words.size() * sizeof(Hash64));
  }

  Diagnostic nodeDiagnostic(int i, const std::string& message,
                            const std::string& pointer = {}) const {
    const NodeSpec& ns = *nodes[i].spec;
    const std::string& at = pointer.empty() ? ns.pointer : pointer;
    return Diagnostic{spec.sourceOf(ns).locate(at), at, ns.id,
                      ns.includedFrom.empty() ? message : message + " " + ns.includedFrom};
  }

  /// `key` extended with the bytes of the files that linked Path params name (the hash
  /// contract: a file's bytes are part of the key of the node reading it).
  NodeKey withLinkedFiles(int i, NodeKey key) {
    const RuntimeNode& n = nodes[i];
    Hasher h;
    h.add(key);
    for (std::size_t j = 0; j < n.linkedParams.size(); ++j) {
      if (n.linkedParams[j]->kind != ParamKind::Path) continue;
      const std::size_t k = n.declaredInputs + j;
      const nlohmann::json name = materialize(n.inputNode[k])[n.inputPort[k]]->toJson();
      if (!name.is_string()) continue;
      std::ifstream in(resolveGraphPath(spec.baseDirOf(*n.spec), name.get<std::string>()),
                       std::ios::binary);
      std::ostringstream bytes;
      bytes << in.rdbuf();
      h.add(bytes.str());
    }
    return h.digest();
  }

  /// Where a param of `ns` is written: /nodes/ID/inputs/NAME when linked, else its params.
  static std::string paramPointer(const NodeSpec& ns, const std::string& param) {
    return appendPointer(ns.pointer + (ns.paramLinks.count(param) ? "/inputs" : "/params"), param);
  }

  /// The node's params with the linked ones filled in from their upstream values, each
  /// checked like a value in the file. nullopt (and the node failed) when one is invalid.
  std::optional<nlohmann::json> linkedParams(int i) {
    RuntimeNode& n = nodes[i];
    const NodeSpec& ns = *n.spec;
    auto fail = [&](const std::string& param, const std::string& message) {
      ++n.stats->failures;
      n.failed = true;
      n.failure = {
          nodeDiagnostic(i, ns.type->name + " failed: " + message, paramPointer(ns, param))};
      n.outHashes.clear();
      return std::nullopt;
    };
    nlohmann::json params = ns.params;
    for (std::size_t j = 0; j < n.linkedParams.size(); ++j) {
      const ParamSpec& ps = *n.linkedParams[j];
      const std::size_t k = n.declaredInputs + j;
      std::string why;
      nlohmann::json value =
          checkLinkedParam(ps, *materialize(n.inputNode[k])[n.inputPort[k]],
                           ns.paramLinks.at(ps.name).str(), spec.baseDirOf(ns), why);
      if (!why.empty()) return fail(ps.name, why);
      params[ps.name] = std::move(value);
    }
    for (const ParamSpec* ps : n.linkedParams)  // a linked mode param may ignore another
      if (std::string why = unusedParamMessage(*ps, params); !why.empty())
        return fail(ps->name, "param '" + ps->name + "' " + why);
    if (ns.type->checkParams)
      if (std::optional<ParamProblem> p = ns.type->checkParams(params))
        return fail(p->param, p->message);
    return params;
  }

  /// Brings key, outHashes (or failure) of every node in the upstream cone of `target` up to
  /// date, computing nodes whose key is not in the cache.
  void resolve(int target) {
    if (!nodes[target].dirty) return;
    // The dirty part of the cone; clean nodes above it have valid keys already.
    std::vector<int> cone;
    std::vector<int> todo{target};
    std::vector<char> seen(nodes.size(), 0);
    seen[target] = 1;
    while (!todo.empty()) {
      int i = todo.back();
      todo.pop_back();
      cone.push_back(i);
      for (int up : nodes[i].inputNode)
        if (up >= 0 && !seen[up] && nodes[up].dirty) {
          seen[up] = 1;
          todo.push_back(up);
        }
    }
    std::sort(cone.begin(), cone.end());  // index order is topological order
    for (int i : cone)
      resolveOne(i);
  }

  void resolveOne(int i) {
    RuntimeNode& n = nodes[i];
    n.dirty = false;
    n.failed = false;
    n.cancelled = false;
    n.failure.clear();
    for (std::size_t k = 0; k < n.inputNode.size(); ++k) {
      int up = n.inputNode[k];
      if (up < 0 || !nodes[up].failed) continue;
      n.failed = true;
      n.cancelled = nodes[up].cancelled;
      n.failure = nodes[up].failure;  // the root cause travels down
      return;
    }
    n.key = computeKey(n);
    if (n.linksPath) n.key = withLinkedFiles(i, n.key);
    if (n.transient && n.hasMemo && n.memoKey == n.key) {
      n.outHashes = n.memoHashes;
      pinned[i] = n.memo;
      ++n.stats->cacheHits;
      return;
    }
    if (auto entry = cache->find(n.key)) {
      n.outHashes = entry->outputHashes;
      pinned[i] = std::move(entry->outputs);
      ++n.stats->cacheHits;
      return;
    }
    compute(i);
  }

  /// The outputs of a resolved, non-failed node: pinned, cached, or recomputed when the
  /// cache evicted them (its inputs are then fetched the same way).
  const std::vector<ValuePtr>& materialize(int i) {
    auto p = pinned.find(i);
    if (p != pinned.end()) return p->second;
    RuntimeNode& n = nodes[i];
    if (n.transient && n.hasMemo && n.memoKey == n.key) {
      ++n.stats->cacheHits;
      return pinned[i] = n.memo;
    }
    if (auto entry = cache->find(nodes[i].key)) {
      ++nodes[i].stats->cacheHits;
      return pinned[i] = std::move(entry->outputs);
    }
    compute(i);
    if (nodes[i].failed) throw EvaluationError(nodes[i].failure);
    return pinned.at(i);
  }

  void compute(int i) {
    RuntimeNode& n = nodes[i];
    const NodeSpec& ns = *n.spec;
    std::vector<ValuePtr> inputs(n.declaredInputs);
    for (std::size_t k = 0; k < n.declaredInputs; ++k)
      if (n.inputNode[k] >= 0) inputs[k] = materialize(n.inputNode[k])[n.inputPort[k]];
    std::optional<nlohmann::json> withLinks;
    if (!n.linkedParams.empty()) {
      withLinks = linkedParams(i);
      if (!withLinks) return;
    }

    // Graphs sharing the cache on other threads: compute each key once.
    while (!cache->claim(n.key)) {
      if (auto entry = cache->find(n.key)) {
        n.outHashes = entry->outputHashes;
        pinned[i] = std::move(entry->outputs);
        ++n.stats->cacheHits;
        return;
      }
    }
    NodeStats& st = *n.stats;
    ++st.evaluations;
    ComputeContext ctx(*ns.type, ns.id, withLinks ? *withLinks : ns.params, std::move(inputs),
                       &progress, &cancelFlag, spec.baseDirOf(ns), &n.moreInputNames);
    auto t0 = std::chrono::steady_clock::now();
    std::string error, errorAt;
    try {
      ctx.throwIfCancelled();
      ns.type->compute(ctx);
      for (std::size_t k = 0; k < ctx.outputs().size() && error.empty(); ++k) {
        const std::string& port = ns.type->outputs[k].name;
        if (!ctx.outputs()[k])
          error = "did not set its output '" + port + "'";
        else if (auto bad = ctx.outputs()[k]->firstNonFinite())
          error = "output '" + port + "' is not finite: " + *bad;
      }
    } catch (const Cancelled& e) {
      error = e.what();
      n.cancelled = true;
      anyCancelled = true;
    } catch (const ParamError& e) {
      error = e.what();
      errorAt = paramPointer(ns, e.param);
    } catch (const std::exception& e) {
      error = e.what();
    } catch (...) {
      error = "unknown exception";
    }
    st.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    st.notes = ctx.notes();
    if (!error.empty()) {
      ++st.failures;
      n.failed = true;
      n.failure = {nodeDiagnostic(i, ns.type->name + " failed: " + error, errorAt)};
      n.outHashes.clear();
      cache->abandon(n.key);
      return;
    }
    CacheEntry entry;
    entry.outputs = ctx.outputs();
    // the cache keeps the last few outputs of each node (cache.hpp): the node is its id and
    // type (a reload keeps its history, another graph's node of the same id shares it)
    entry.owner = hashBytes(ns.id.data(), ns.id.size(), n.typeHash);
    for (std::size_t k = 0; k < entry.outputs.size(); ++k) {
      std::optional<Hash64> h = entry.outputs[k]->contentHash();
      // Without a content hash, the output's identity is its producer's key and port.
      Hash64 salt[2] = {n.key, k};
      entry.outputHashes.push_back(h ? *h : hashBytes(salt, sizeof salt, 1));
      entry.bytes += entry.outputs[k]->approxBytes();
    }
    n.outHashes = entry.outputHashes;
    pinned[i] = entry.outputs;
    if (n.transient) {
      n.memo = entry.outputs;
      n.memoHashes = entry.outputHashes;
      n.memoKey = n.key;
      n.hasMemo = true;
      cache->abandon(n.key);  // release the claim: nothing goes into the shared cache
    } else {
      cache->insert(n.key, std::move(entry));
    }
  }

  std::pair<int, int> locateOutput(std::string_view name) const {
    PortRef ref;
    auto it = spec.outputs.find(std::string(name));
    if (it != spec.outputs.end()) {
      ref = it->second;
    } else if (auto alias = spec.portAliases.find(std::string(name));
               alias != spec.portAliases.end()) {
      ref = alias->second;  // "INSTANCE.OUTPUT" of a sub-graph
    } else if (auto dot = name.find('.'); dot != std::string_view::npos) {
      ref = {std::string(name.substr(0, dot)), std::string(name.substr(dot + 1))};
    } else {
      std::vector<std::string> names;
      for (const auto& [n, r] : spec.outputs)
        names.push_back(n);
      throw GraphError({makeDiagnostic(
          "unknown output '" + std::string(name) + "'" + didYouMean(name, names), "", "/outputs")});
    }
    auto ni = index.find(ref.node);
    if (ni == index.end()) {
      std::vector<std::string> ids;
      for (const NodeSpec& n : spec.nodes)
        ids.push_back(n.id);
      throw GraphError({makeDiagnostic("unknown node '" + ref.node + "' in '" + std::string(name) +
                                           "'" + didYouMean(ref.node, ids),
                                       "", "")});
    }
    const NodeSpec& ns = spec.nodes[ni->second];
    int port = portIndex(ns.type->outputs, ref.port);
    if (port < 0) {
      std::vector<std::string> ports;
      for (const PortSpec& p : ns.type->outputs)
        ports.push_back(p.name);
      throw GraphError(
          {{spec.sourceOf(ns).locate(ns.pointer), ns.pointer, ns.id,
            ns.type->name + " has no output '" + ref.port + "'" + didYouMean(ref.port, ports)}});
    }
    return {ni->second, port};
  }

  ValuePtr pull(std::string_view name) {
    auto [node, port] = locateOutput(name);
    cancelFlag = false;
    struct EndOfPull {
      Impl& g;
      ~EndOfPull() {
        g.pinned.clear();
        g.forgetCancelled();
      }
    } endOfPull{*this};
    resolve(node);
    RuntimeNode& n = nodes[node];
    auto withRequest = [&](std::vector<Diagnostic> d) {
      d.front().message += " (while evaluating '" + std::string(name) + "')";
      return d;
    };
    if (n.failed) throw EvaluationError(withRequest(n.failure));
    try {
      return materialize(node)[port];
    } catch (const EvaluationError& e) {
      throw EvaluationError(withRequest(e.diagnostics()));
    }
  }

  std::pair<int, const ParamSpec*> locateParam(std::string_view given) const {
    const std::string resolved = spec.resolveParamAddress(given);  // sub-graph inputs
    const std::string_view address = resolved;
    auto dot = address.find('.');
    std::string id(address.substr(0, dot));
    auto ni = index.find(id);
    if (dot == std::string_view::npos || ni == index.end()) {
      std::vector<std::string> ids;
      for (const NodeSpec& n : spec.nodes)
        ids.push_back(n.id);
      std::string msg = dot == std::string_view::npos
                            ? "'" + std::string(address) + "' is not of the form node.param"
                            : "unknown node '" + id + "'" + didYouMean(id, ids);
      throw GraphError({makeDiagnostic(msg, "", "")});
    }
    const NodeSpec& ns = spec.nodes[ni->second];
    std::string name(address.substr(dot + 1));
    const ParamSpec* ps = ns.type->findParam(name);
    if (!ps) {
      std::vector<std::string> names;
      for (const ParamSpec& p : ns.type->params)
        names.push_back(p.name);
      throw GraphError({makeDiagnostic(
          "unknown param '" + name + "' of " + ns.type->name + didYouMean(name, names), ns.id,
          ns.pointer + "/params")});
    }
    return {ni->second, ps};
  }
};

Graph::Graph(GraphSpec spec, const Registry& registry, GraphOptions options)
    : impl_(std::make_unique<Impl>()) {
  impl_->registry = &registry;
  impl_->cache = options.cache ? options.cache : std::make_shared<Cache>();
  impl_->transient = std::move(options.transient);
  impl_->build(std::move(spec));
}

Graph Graph::fromFile(const std::string& path, const Registry& registry, GraphOptions options) {
  return Graph(loadGraphFile(path, registry), registry, std::move(options));
}

Graph Graph::fromString(std::string_view text, const Registry& registry, const std::string& name,
                        GraphOptions options) {
  return Graph(parseGraph(text, name, registry), registry, std::move(options));
}

Graph::~Graph() = default;
Graph::Graph(Graph&&) noexcept = default;
Graph& Graph::operator=(Graph&&) noexcept = default;

const GraphSpec& Graph::spec() const {
  return impl_->spec;
}

std::vector<std::string> Graph::outputNames() const {
  std::vector<std::string> names;
  for (const auto& [n, r] : impl_->spec.outputs)
    names.push_back(n);
  return names;
}

void Graph::setParam(std::string_view address, const nlohmann::json& value) {
  auto [i, ps] = impl_->locateParam(address);
  NodeSpec& ns = impl_->spec.nodes[i];
  if (auto link = ns.paramLinks.find(ps->name); link != ns.paramLinks.end()) {
    const std::string at = appendPointer(ns.pointer + "/inputs", ps->name);
    throw GraphError({{impl_->spec.sourceOf(ns).locate(at), at, ns.id,
                       linkedParamSetMessage(ps->name, link->second.str())}});
  }
  const std::string pointer = ns.pointer + "/params/" + ps->name;
  nlohmann::json canonical;
  if (value.is_null()) {  // null resets to the default
    if (ps->required)
      throw GraphError({makeDiagnostic("param '" + ps->name + "' is required", ns.id, pointer)});
    std::string why;
    if (!ps->defaultValue.is_null()) canonical = canonicalParam(*ps, ps->defaultValue, why);
  } else {
    std::string why;
    canonical = canonicalParam(*ps, value, why);
    if (why.empty() && ps->kind == ParamKind::Path)
      why = pathProblem(impl_->spec.baseDirOf(ns), canonical.get<std::string>());
    if (why.empty()) {  // read by the node's mode (with the other params as they are now)?
      nlohmann::json withValue = ns.params;
      withValue[ps->name] = canonical;
      why = unusedParamMessage(*ps, withValue);
    }
    if (!why.empty())
      throw GraphError({makeDiagnostic("param '" + ps->name + "' " + why, ns.id, pointer)});
  }
  if (ns.type->checkParams) {  // e.g. Number's value within its min / max
    nlohmann::json withValue = ns.params;
    if (canonical.is_null())
      withValue.erase(ps->name);
    else
      withValue[ps->name] = canonical;
    if (std::optional<ParamProblem> p = ns.type->checkParams(withValue)) {
      const std::string at = Impl::paramPointer(ns, p->param);
      throw GraphError({{impl_->spec.sourceOf(ns).locate(at), at, ns.id, p->message}});
    }
  }
  auto current = ns.params.find(ps->name);
  bool had = current != ns.params.end();
  if (had && *current == canonical) return;
  if (!had && canonical.is_null()) return;
  if (canonical.is_null())
    ns.params.erase(ps->name);
  else
    ns.params[ps->name] = canonical;
  impl_->nodes[i].paramsHash = impl_->paramsHash(ns);
  impl_->markDirty(i);
}

nlohmann::json Graph::param(std::string_view address) const {
  auto [i, ps] = impl_->locateParam(address);
  const nlohmann::json& params = impl_->spec.nodes[i].params;
  auto it = params.find(ps->name);
  return it == params.end() ? nlohmann::json() : *it;
}

ValuePtr Graph::evaluate(std::string_view outputOrPort) {
  return impl_->pull(outputOrPort);
}

std::vector<OutputResult> Graph::evaluateAll() {
  std::vector<OutputResult> results;
  for (const std::string& name : outputNames()) {
    OutputResult r{name, nullptr, {}};
    try {
      r.value = evaluate(name);
    } catch (const EvaluationError& e) {
      r.diagnostics = e.diagnostics();
    }
    results.push_back(std::move(r));
  }
  return results;
}

void Graph::reload() {
  if (impl_->spec.file.empty() || impl_->spec.file.front() == '<')
    throw GraphError(
        {makeDiagnostic("this graph was not loaded from a file: nothing to reload", "", "")});
  impl_->build(loadGraphFile(impl_->spec.file, *impl_->registry));
}

void Graph::reloadFromString(std::string_view text) {
  impl_->build(parseGraph(text, impl_->spec.file, *impl_->registry));
}

GraphStats Graph::stats() const {
  GraphStats s;
  s.nodes = impl_->stats;
  s.cache = impl_->cache->stats();
  return s;
}

void Graph::resetStats() {
  for (auto& [id, s] : impl_->stats)
    s = NodeStats{};
}

Cache& Graph::cache() {
  return *impl_->cache;
}

void Graph::setProgressHandler(ProgressHandler handler) {
  impl_->progress = std::move(handler);
}

void Graph::cancel() {
  impl_->cancelFlag = true;
}

}  // namespace vaultgraph
