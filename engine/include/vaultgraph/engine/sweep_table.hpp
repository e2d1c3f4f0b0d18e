// Sweep result files: CSV (one header line, one line per row) or JSON lines, chosen by the
// file extension. Both start every row with its index, so that resuming (skip the rows a
// file already has) and merging shard files (sort by index) work on lines alone.
//
// CSV columns: index, each varied param, each metric, status (ok|error), error, seconds.
// JSONL rows: {"index", "params": {...}, "metrics": {...}, "status", "error", "seconds"}.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "vaultgraph/engine/sweep.hpp"

namespace vaultgraph {

enum class TableFormat { Csv, Jsonl };
/// By extension: .csv or .jsonl / .ndjson; throws GraphError for anything else.
TableFormat tableFormatFor(const std::string& path);

std::string tableHeader(TableFormat format, const SweepSpec& spec);  ///< "" for JSONL
std::string tableLine(TableFormat format, const SweepSpec& spec, const SweepResult& r);

/// The complete lines of a result file by row index (a truncated last line, as an
/// interrupted run may leave, is dropped), and its header line (CSV).
struct TableContents {
  std::string header;
  std::map<std::size_t, std::string> lines;
};
TableContents readTable(const std::string& path, TableFormat format);
/// The same for a finished table (`vaultgraph merge`): every line must be what a sweep
/// writes, else GraphError at FILE:LINE. CSV: a header "index,...,status,error,seconds", then
/// rows of as many cells starting with an index and with status ok or error. JSONL: objects
/// with an integer "index" and a "status". A truncated last line is an error too.
TableContents readFinishedTable(const std::string& path, TableFormat format);

/// Writes header + lines sorted by index to `path` atomically (temp file + rename).
void writeTable(const std::string& path, const TableContents& contents);

}  // namespace vaultgraph
