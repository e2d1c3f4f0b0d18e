// `vaultgraph sweep GRAPH --vary node.param=SPEC ... --metric NAME=node.port[:field] ...
//  --out results.csv|jsonl [--zip] [--samples N --method random|lhs --seed S] [--jobs N]
//  [--shard K/N] [--resume]` and `vaultgraph merge SHARD... --out FILE` (docs/sweeps.md).
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <mutex>

#include "byte_size.hpp"
#include "commands.hpp"
#include "diagnostics_output.hpp"
#include "set_assignment.hpp"

namespace vaultgraph::cli {

namespace {

/// Shard (0-based k, n) from --shard K/N (1-based K) or SLURM's array variables.
bool shardFrom(const std::string& text, std::size_t& k, std::size_t& n, std::string& error) {
  k = 0;
  n = 1;
  if (text.empty()) {
    const char* id = std::getenv("SLURM_ARRAY_TASK_ID");
    const char* count = std::getenv("SLURM_ARRAY_TASK_COUNT");
    if (!id || !count) return true;
    const char* min = std::getenv("SLURM_ARRAY_TASK_MIN");
    long long i = std::atoll(id) - (min ? std::atoll(min) : 0), c = std::atoll(count);
    if (c < 1 || i < 0 || i >= c) {
      error = "SLURM_ARRAY_TASK_ID/COUNT do not describe a shard";
      return false;
    }
    k = std::size_t(i);
    n = std::size_t(c);
    return true;
  }
  auto slash = text.find('/');
  char* end1 = nullptr;
  char* end2 = nullptr;
  long long kk = std::strtoll(text.c_str(), &end1, 10);
  long long nn = slash == std::string::npos ? 0 : std::strtoll(text.c_str() + slash + 1, &end2, 10);
  if (slash == std::string::npos || end1 != text.c_str() + slash || !end2 || *end2 || nn < 1 ||
      kk < 1 || kk > nn) {
    error = "--shard " + text + ": expected K/N with 1 <= K <= N";
    return false;
  }
  k = std::size_t(kk - 1);
  n = std::size_t(nn);
  return true;
}

class ProgressBar {
 public:
  ProgressBar() : enabled_(isatty(2) != 0), start_(std::chrono::steady_clock::now()) {}
  void update(std::size_t done, std::size_t total) {
    if (!enabled_) return;
    std::lock_guard<std::mutex> lock(mutex_);
    auto now = std::chrono::steady_clock::now();
    if (done != total && now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    double s = std::chrono::duration<double>(now - start_).count();
    double rate = s > 0 ? double(done) / s : 0;
    double eta = rate > 0 ? double(total - done) / rate : 0;
    const int width = 30;
    int filled = total ? int(width * double(done) / double(total)) : width;
    std::fprintf(stderr, "\r[%s%s] %zu/%zu rows  %.1f rows/s  ETA %ds ",
                 std::string(std::size_t(filled), '#').c_str(),
                 std::string(std::size_t(width - filled), ' ').c_str(), done, total, rate,
                 int(eta));
    if (done == total) std::fprintf(stderr, "\n");
  }

 private:
  bool enabled_;
  std::mutex mutex_;
  std::chrono::steady_clock::time_point start_, last_{};
};

}  // namespace

int sweepCommand(const SweepOptionsCli& o) {
  GraphSpec spec;
  SweepSpec sweep;
  try {
    spec = loadGraphFile(o.graph, builtinRegistry());
    sweep = sweepFromGraph(spec);
  } catch (const GraphError& e) {
    printDiagnostics(e.diagnostics());
    return kInvalid;
  }
  std::vector<Diagnostic> errors;
  try {
    if (o.zip) sweep.zip = true;
    if (o.samples) sweep.samples = o.samples;
    if (!o.method.empty()) sweep.method = o.method;
    if (o.seedGiven) sweep.seed = o.seed;
    if (sweep.method != "random" && sweep.method != "lhs")
      errors.push_back(
          makeDiagnostic("--method must be random or lhs, found '" + sweep.method + "'"));
    for (const std::string& v : o.vary) {
      auto eq = v.find('=');
      if (eq == std::string::npos) {
        errors.push_back(makeDiagnostic("--vary " + v + ": expected node.param=SPEC"));
        continue;
      }
      try {
        SweepAxis axis = parseAxis(v.substr(0, eq), v.substr(eq + 1), sweep.samples > 0);
        auto same = std::find_if(sweep.axes.begin(), sweep.axes.end(),
                                 [&](const SweepAxis& a) { return a.param == axis.param; });
        if (same != sweep.axes.end())
          *same = axis;
        else
          sweep.axes.push_back(axis);
      } catch (const GraphError& e) {
        errors.insert(errors.end(), e.diagnostics().begin(), e.diagnostics().end());
      }
    }
    for (const std::string& m : o.metrics) {
      try {
        SweepMetric metric = parseMetric(m);
        auto same = std::find_if(sweep.metrics.begin(), sweep.metrics.end(),
                                 [&](const SweepMetric& x) { return x.name == metric.name; });
        if (same != sweep.metrics.end())
          *same = metric;
        else
          sweep.metrics.push_back(metric);
      } catch (const GraphError& e) {
        errors.insert(errors.end(), e.diagnostics().begin(), e.diagnostics().end());
      }
    }
    if (sweep.metrics.empty())
      errors.push_back(
          makeDiagnostic("no --metric given (and no \"metrics\" in the graph's sweep block)"));
    if (errors.empty()) checkSweep(sweep, spec);
  } catch (const GraphError& e) {
    errors.insert(errors.end(), e.diagnostics().begin(), e.diagnostics().end());
  }
  std::size_t shardK = 0, shardN = 1;
  std::string shardError;
  if (!shardFrom(o.shard, shardK, shardN, shardError)) errors.push_back(makeDiagnostic(shardError));
  TableFormat format = TableFormat::Csv;
  try {
    format = tableFormatFor(o.out);
  } catch (const GraphError& e) {
    errors.insert(errors.end(), e.diagnostics().begin(), e.diagnostics().end());
  }
  std::vector<SweepRow> rows;
  if (errors.empty()) try {
      rows = shardRows(sweepRows(sweep), shardK, shardN);
    } catch (const GraphError& e) {
      errors.insert(errors.end(), e.diagnostics().begin(), e.diagnostics().end());
    }
  if (!errors.empty()) {
    printDiagnostics(errors);
    return kInvalid;
  }
  // Params set on the command line apply to every row (before the varied ones).
  if (!o.sets.empty()) {
    Graph probe(spec, builtinRegistry());
    if (auto setErrors = applyAssignments(probe, o.sets); !setErrors.empty()) {
      printDiagnostics(setErrors);
      return kInvalid;
    }
    spec = probe.spec();
  }

  const std::string header = tableHeader(format, sweep);
  TableContents existing;
  if (o.resume) {
    existing = readTable(o.out, format);
    if (!existing.lines.empty() && format == TableFormat::Csv && existing.header != header) {
      std::cerr << "error: --resume: " << o.out << " has other columns:\n  " << existing.header
                << "\nexpected:\n  " << header << '\n';
      return kInvalid;
    }
    std::vector<SweepRow> todo;
    for (SweepRow& r : rows)
      if (!existing.lines.count(r.index)) todo.push_back(std::move(r));
    rows = std::move(todo);
  }
  // Rows are appended (and flushed) as they finish, so an interrupted run can be resumed;
  // at the end the file is rewritten sorted by index.
  if (!o.resume || existing.lines.empty()) {
    existing.header = header;
    writeTable(o.out, existing);
  } else {
    writeTable(o.out, existing);  // drops a truncated last line
  }
  std::ofstream out(o.out, std::ios::binary | std::ios::app);
  ProgressBar bar;
  SweepOptions options;
  options.jobs = o.jobs;
  if (!o.cacheBudget.empty())  // (main's --cache-budget validator has checked the size)
    options.cache =
        std::make_shared<Cache>(parseBytes(o.cacheBudget), 0);  // no history (sweep.cpp)
  options.onResult = [&](const SweepResult& r) {
    out << tableLine(format, sweep, r) << '\n' << std::flush;
  };
  options.progress = [&](std::size_t done, std::size_t total) { bar.update(done, total); };
  SweepStats stats = runSweep(spec, builtinRegistry(), sweep, rows, options);
  out.close();
  TableContents all = readTable(o.out, format);
  all.header = format == TableFormat::Csv ? header : "";
  writeTable(o.out, all);
  std::cerr << "sweep: " << stats.rows << " rows (" << stats.failed << " failed) in "
            << stats.seconds << " s";
  if (shardN > 1) std::cerr << ", shard " << shardK + 1 << "/" << shardN;
  std::cerr << " -> " << o.out << '\n';
  if (o.stats) std::cerr << stats.graph.toJson().dump(2) << '\n';
  return kOk;
}

int mergeCommand(const std::vector<std::string>& inputs, const std::string& outPath) {
  TableFormat format;
  try {
    format = tableFormatFor(outPath);
  } catch (const GraphError& e) {
    printDiagnostics(e.diagnostics());
    return kInvalid;
  }
  TableContents merged;
  bool first = true;
  for (const std::string& in : inputs) {
    if (tableFormatFor(in) != format) {
      std::cerr << "error: " << in << ": not the same format as " << outPath << '\n';
      return kInvalid;
    }
    TableContents t;
    try {
      t = readFinishedTable(in, format);
    } catch (const GraphError& e) {
      printDiagnostics(e.diagnostics());
      return kInvalid;
    }
    if (first) merged.header = t.header;
    if (format == TableFormat::Csv && t.header != merged.header) {
      std::cerr << "error: " << in << ": its columns differ from " << inputs.front() << '\n';
      return kInvalid;
    }
    first = false;
    for (auto& [index, line] : t.lines) {
      auto [it, added] = merged.lines.emplace(index, line);
      if (!added && it->second != line) {
        // the same row twice (overlapping shards): keep the first, they differ only in time
      }
    }
  }
  writeTable(outPath, merged);
  std::cerr << "merge: " << merged.lines.size() << " rows from " << inputs.size() << " files -> "
            << outPath << '\n';
  return kOk;
}

}  // namespace vaultgraph::cli
