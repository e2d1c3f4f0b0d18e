// Engine overhead on a chain of trivial nodes (issue 2 targets: < 2 us per cached node,
// < 20 us engine overhead per evaluated node).
//
//   engine_bench [N=10000] [REPEATS=15]
//
// Scenarios, each the median of REPEATS runs:
//   parse      parse + validate the N-node graph text
//   cold       first evaluation of the tail: every node runs (compute is trivial, so this is
//              the engine's overhead per evaluated node)
//   cached     a second graph on the same cache evaluates the tail: every node's key is
//              computed and found (the cost per cached node)
//   clean      evaluating the tail again with nothing changed
//   tail       one param change at the tail node, then evaluate
//   head       one param change at the head node, then evaluate: all N nodes run again
//
// Two chains: "input", node i's input x linked from node i-1's output (as before), and
// "param", node i's param x linked from node i-1's output ("inputs": {"x": "n(i-1).value"},
// issue 12): the cost of a param link against an input link.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bench_common.hpp"

using namespace vaultgraph;
using namespace vaultgraph::bench;

namespace {

// value = param x + offset: the param-linked chain's node.
NodeType incParamNode() {
  NodeType t;
  t.name = "IncParam";
  t.summary = "x + offset, x a param.";
  t.outputs = {{"value", "Number", true, "x + offset"}};
  ParamSpec x;
  x.name = "x";
  x.kind = ParamKind::Number;
  x.defaultValue = 0.0;
  ParamSpec offset = x;
  offset.name = "offset";
  offset.defaultValue = 1.0;
  t.params = {x, offset};
  t.compute = [](ComputeContext& ctx) {
    ctx.setOutput("value", makeValue<NumberValue>(ctx.number("x") + ctx.number("offset")));
  };
  return t;
}

// Node i adds i + 1, so that no two nodes share a key (the cache is content-addressed: two
// nodes with equal type, params and inputs would share one entry). `type` is Inc (x an
// input) or IncParam (x a param); either way "inputs": {"x": ...} links it.
std::string chainGraph(int n, const std::string& type) {
  std::string text = "{\"vaultgraph\": 1, \"nodes\": {\"n0\": {\"type\": \"" + type + "\"}";
  for (int i = 1; i < n; ++i)
    text += ",\n\"n" + std::to_string(i) + "\": {\"type\": \"" + type +
            "\", \"params\": {\"offset\": " + std::to_string(i + 1) + "}, \"inputs\": {\"x\": \"n" +
            std::to_string(i - 1) + ".value\"}}";
  text += "}, \"outputs\": {\"tail\": \"n" + std::to_string(n - 1) + ".value\"}}";
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 10000;
  const int repeats = argc > 2 ? std::atoi(argv[2]) : 15;
  if (n < 2 || repeats < 1) {
    std::fprintf(stderr, "usage: engine_bench [N>=2] [REPEATS>=1]\n");
    return 2;
  }
  Registry registry;
  registry.add(incNode());
  registry.add(incParamNode());
  const std::string tail = "n" + std::to_string(n - 1);
  std::printf("engine_bench: chain of %d trivial nodes, median of %d runs\n", n, repeats);
  for (const char* type : {"Inc", "IncParam"}) {
    const std::string text = chainGraph(n, type);
    std::vector<double> parse, cold, cached, clean, tailChange, headChange;
    double check = 0;
    for (int r = 0; r < repeats; ++r) {
      auto t0 = Clock::now();
      GraphSpec spec = parseGraph(text, "<chain>", registry);
      parse.push_back(seconds(t0));

      auto cache = std::make_shared<Cache>();
      Graph g(spec, registry, {cache});
      t0 = Clock::now();
      check = dynamic_cast<const NumberValue&>(*g.evaluate("tail")).value;
      cold.push_back(seconds(t0));

      Graph g2(spec, registry, {cache});
      t0 = Clock::now();
      g2.evaluate("tail");
      cached.push_back(seconds(t0));

      t0 = Clock::now();
      g2.evaluate("tail");
      clean.push_back(seconds(t0));

      g2.setParam(tail + ".offset", -1.0 - r);
      t0 = Clock::now();
      g2.evaluate("tail");
      tailChange.push_back(seconds(t0));

      g2.setParam("n0.offset", -1.0 - r);
      t0 = Clock::now();
      g2.evaluate("tail");
      headChange.push_back(seconds(t0));
      if (g2.stats().nodes.at("n1").evaluations != 1) {
        std::fprintf(stderr, "unexpected evaluation count\n");
        return 1;
      }
    }
    if (check != double(n) * (n + 1) / 2) {
      std::fprintf(stderr, "wrong result %g\n", check);
      return 1;
    }
    auto row = [&](const char* name, const std::vector<double>& s, const char* per) {
      double m = median(s);
      std::printf("%-8s %10.3f ms total   %8.3f us %s\n", name, m * 1e3, m * 1e6 / n, per);
    };
    std::printf("-- x linked as %s\n", std::string(type) == "Inc" ? "an input" : "a param");
    row("parse", parse, "per node (parse + validate)");
    row("cold", cold, "per evaluated node");
    row("cached", cached, "per cached node");
    row("clean", clean, "per node (nothing changed)");
    row("tail", tailChange, "per node (param change at the tail)");
    row("head", headChange, "per evaluated node (param change at the head)");
  }
  return 0;
}
