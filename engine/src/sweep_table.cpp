// Sweep result files, CSV or JSON lines (see sweep_table.hpp).
#include "vaultgraph/engine/sweep_table.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "vaultgraph/engine/json_source.hpp"

namespace vaultgraph {

using nlohmann::json;

namespace {

std::string csvCell(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s)
    out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string csvValue(const json& v) {
  return v.is_string() ? csvCell(v.get<std::string>()) : csvCell(v.dump());
}

/// Cells of one CSV line (quoted cells may hold commas and doubled quotes); -1 when a quote
/// is not closed.
long csvCellCount(const std::string& line) {
  long cells = 1;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (line[i] == '"') {
      if (quoted && i + 1 < line.size() && line[i + 1] == '"')
        ++i;
      else
        quoted = !quoted;
    } else if (line[i] == ',' && !quoted) {
      ++cells;
    }
  }
  return quoted ? -1 : cells;
}

/// The cell at `index` of a line whose quotes balance (unquoted cells only).
std::string csvCellAt(const std::string& line, long index) {
  long cell = 0;
  bool quoted = false;
  std::string out;
  for (char c : line) {
    if (c == '"') quoted = !quoted;
    if (c == ',' && !quoted) {
      ++cell;
      continue;
    }
    if (cell == index) out += c;
  }
  return out;
}

std::string number(double seconds) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6f", seconds);
  return buf;
}

}  // namespace

TableFormat tableFormatFor(const std::string& path) {
  auto ends = [&](const char* ext) {
    std::string e(ext);
    return path.size() >= e.size() && path.compare(path.size() - e.size(), e.size(), e) == 0;
  };
  if (ends(".csv")) return TableFormat::Csv;
  if (ends(".jsonl") || ends(".ndjson")) return TableFormat::Jsonl;
  throw GraphError({makeDiagnostic("--out " + path + ": use a .csv or .jsonl file")});
}

std::string tableHeader(TableFormat format, const SweepSpec& spec) {
  if (format == TableFormat::Jsonl) return "";
  std::string h = "index";
  for (const SweepAxis& a : spec.axes)
    h += "," + csvCell(a.param);
  for (const SweepMetric& m : spec.metrics)
    h += "," + csvCell(m.name);
  return h + ",status,error,seconds";
}

std::string tableLine(TableFormat format, const SweepSpec& spec, const SweepResult& r) {
  if (format == TableFormat::Jsonl) {
    json params = json::object(), metrics = json::object();
    for (std::size_t k = 0; k < spec.axes.size(); ++k)
      params[spec.axes[k].param] = r.values[k];
    for (std::size_t k = 0; k < spec.metrics.size(); ++k)
      metrics[spec.metrics[k].name] = r.metrics[k];
    json row = {{"index", r.index},
                {"params", params},
                {"metrics", metrics},
                {"status", r.ok ? "ok" : "error"},
                {"seconds", std::stod(number(r.seconds))}};
    if (!r.ok) row["error"] = r.error;
    // "index" first, so that resume and merge can read it from the line's start
    const std::string head = "{\"index\":" + std::to_string(r.index);
    row.erase("index");
    return head + (row.empty() ? "}" : "," + row.dump().substr(1));
  }
  std::string line = std::to_string(r.index);
  for (const json& v : r.values)
    line += "," + csvValue(v);
  for (const json& m : r.metrics)
    line += "," + (m.is_null() ? std::string() : csvValue(m));
  std::string error = r.error;  // one line per row, also for multi-line messages
  std::replace(error.begin(), error.end(), '\n', ' ');
  line += r.ok ? ",ok," : ",error," + csvCell(error);
  return line + "," + number(r.seconds);
}

TableContents readTable(const std::string& path, TableFormat format) {
  TableContents t;
  std::ifstream in(path, std::ios::binary);
  if (!in) return t;
  std::stringstream all;
  all << in.rdbuf();
  std::string text = all.str();
  std::size_t start = 0;
  bool first = true;
  while (start < text.size()) {
    std::size_t nl = text.find('\n', start);
    if (nl == std::string::npos) break;  // a truncated last line: an interrupted write
    std::string line = text.substr(start, nl - start);
    start = nl + 1;
    if (format == TableFormat::Csv && first) {
      t.header = line;
      first = false;
      continue;
    }
    first = false;
    std::size_t pos = format == TableFormat::Csv ? 0 : line.find(':') + 1;
    if (format == TableFormat::Jsonl && line.rfind("{\"index\":", 0) != 0) continue;
    char* end = nullptr;
    unsigned long long index = std::strtoull(line.c_str() + pos, &end, 10);
    if (end == line.c_str() + pos) continue;
    t.lines[std::size_t(index)] = line;
  }
  return t;
}

TableContents readFinishedTable(const std::string& path, TableFormat format) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw GraphError({makeDiagnostic(path + ": cannot read")});
  std::stringstream all;
  all << in.rdbuf();
  const std::string text = all.str();
  auto fail = [&](int line, const std::string& message) {
    throw GraphError({Diagnostic{SourceLoc{path, line, 1}, "", "", message}});
  };
  const char* what =
      format == TableFormat::Csv
          ? "not a sweep table: expected a CSV header \"index,...,status,error,seconds\""
          : "not a sweep table";
  TableContents t;
  long headerCells = 0;
  int lineNo = 0;
  for (std::size_t start = 0; start < text.size();) {
    ++lineNo;
    const std::size_t nl = text.find('\n', start);
    if (nl == std::string::npos)
      fail(lineNo, "the last line is truncated (an interrupted sweep? --resume completes it)");
    const std::string line = text.substr(start, nl - start);
    start = nl + 1;
    if (format == TableFormat::Csv && lineNo == 1) {
      headerCells = csvCellCount(line);
      const std::string tail = ",status,error,seconds";
      if (line.rfind("index,", 0) != 0 || line.size() < tail.size() ||
          line.compare(line.size() - tail.size(), tail.size(), tail) != 0 || headerCells < 4)
        fail(lineNo, what);
      t.header = line;
      continue;
    }
    std::size_t index = 0;
    if (format == TableFormat::Csv) {
      const std::size_t digits = line.find_first_not_of("0123456789");
      if (digits == 0 || digits == std::string::npos || line[digits] != ',')
        fail(lineNo, "a row must start with its index, found '" + line.substr(0, 40) + "'");
      if (csvCellCount(line) != headerCells)
        fail(lineNo, "a row of " + std::to_string(csvCellCount(line)) +
                         " cells under a header of " + std::to_string(headerCells));
      const std::string status = csvCellAt(line, headerCells - 3);
      if (status != "ok" && status != "error")
        fail(lineNo, "status must be ok or error, found '" + status + "'");
      index = std::stoull(line.substr(0, digits));
    } else {
      LocatedJson parsed = parseLocatedJson(line, path);  // depth-limited
      if (!parsed.syntaxOk || !parsed.diagnostics.empty())
        fail(lineNo, std::string(what) + ": a line is not JSON");
      const json& row = parsed.value;
      if (!row.is_object() || !row.contains("index") || !row["index"].is_number_integer() ||
          row["index"].get<std::int64_t>() < 0 || !row.contains("status") ||
          !row["status"].is_string())
        fail(lineNo, std::string(what) + ": a row needs an integer \"index\" and a \"status\"");
      index = row["index"].get<std::size_t>();
    }
    t.lines.emplace(index, line);
  }
  if (format == TableFormat::Csv && lineNo == 0) fail(0, "empty: " + std::string(what));
  return t;
}

void writeTable(const std::string& path, const TableContents& contents) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!contents.header.empty()) out << contents.header << '\n';
    for (const auto& [index, line] : contents.lines)
      out << line << '\n';
    out.close();
    if (!out) throw GraphError({makeDiagnostic(path + ": cannot write")});
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw GraphError({makeDiagnostic(path + ": cannot rename into place: " + ec.message())});
}

}  // namespace vaultgraph
