// `vaultgraph serve GRAPH [--port P] [--host H] [--open]`: the browser studio (server/).
// Loads the graph like `session` does, finds the page's files beside the binary, prints the
// URL and serves until interrupted.
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "diagnostics_output.hpp"
#include "open_url.hpp"
#include "session_line.hpp"
#include "studio_file_guard.hpp"
#include "studio_server.hpp"

namespace vaultgraph::cli {

namespace {

namespace fs = std::filesystem;

/// build/web beside build/vaultgraph, or PREFIX/share/vaultgraph/web beside PREFIX/bin.
std::string defaultWebRoot() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return "web";
  for (const fs::path& candidate :
       {exe.parent_path() / "web", exe.parent_path().parent_path() / "share/vaultgraph/web"})
    if (fs::is_regular_file(candidate / "index.html", ec)) return candidate.string();
  return (exe.parent_path() / "web").string();
}

bool isLoopback(const std::string& host) {
  return host == "127.0.0.1" || host == "localhost" || host == "::1" || host.rfind("127.", 0) == 0;
}

}  // namespace

int serveCommand(const ServeOptions& options) {
  server::StudioOptions studio;
  studio.graphPath = options.graph;
  studio.host = options.host == "localhost" ? "127.0.0.1" : options.host;
  studio.port = options.port;
  studio.webRoot = options.webRoot.empty() ? defaultWebRoot() : options.webRoot;
  studio.handleLine = [](Graph& graph, const std::string& line) {
    if (std::optional<std::string> refused = refusedByStudio(graph, line)) return *refused;
    bool more = true;
    return handleSessionLine(graph, line, more);
  };
  if (!fs::is_regular_file(fs::path(studio.webRoot) / "index.html")) {
    std::cerr << "error: the studio page is not in " << studio.webRoot
              << " (no index.html; build the 'web' target, or pass --web-root)\n";
    return kInvalid;
  }
  std::optional<Graph> graph;
  try {
    graph.emplace(load(options.graph));
  } catch (const GraphError& e) {
    printDiagnostics(e.diagnostics());
    return kInvalid;
  }
  if (!isLoopback(studio.host))
    std::cerr << "warning: serving on " << studio.host
              << ": anyone who can reach this address can read and drive the graph '"
              << options.graph << "' (no authentication)\n";
  try {
    server::serveStudio(std::move(*graph), studio, [&](const std::string& url) {
      std::cout << "vaultgraph serve: " << url << std::endl;
      if (options.open) openUrl(url);
    });
  } catch (const std::exception& e) {
    std::cerr << "error: cannot serve on " << studio.host << ":" << studio.port << ": " << e.what()
              << '\n';
    return kInvalid;
  }
  return kOk;
}

}  // namespace vaultgraph::cli
