// `vaultgraph serve`: the studio server. One live Graph, an HTTP server for the page's static
// files and a WebSocket (at /ws) that carries the JSON-lines session protocol
// (docs/session-protocol.md), one request per text message, plus what only a live page
// needs: binary replies for geometry (array_message.hpp), and pushes (a hello with the graph's
// description, another client's change, a file reload, progress of long nodes).
//
// Threads: the network runs on one thread (asio), the Graph on one worker thread that takes
// the requests of every client in arrival order, so several clients share one graph and each
// sees the others' changes. A client that goes away mid-evaluation only loses its reply.
#pragma once

#include <cstddef>
#include <functional>
#include <string>

#include "vaultgraph/vaultgraph.hpp"

namespace vaultgraph::server {

struct StudioOptions {
  std::string graphPath;
  std::string host = "127.0.0.1";
  unsigned short port = 8080;  ///< 0: any free port
  std::string webRoot;         ///< the folder of the page's files
  /// Longer text messages get an error reply (the connection stays); messages beyond
  /// 16 times this close the connection (WebSocket status 1009).
  std::size_t maxMessageBytes = 1 << 20;
  int watchMilliseconds = 200;  ///< how often the graph file is checked for a save
  /// Answers one session request line (the CLI passes `vaultgraph session`'s handler, so
  /// both transports speak one protocol).
  std::function<std::string(Graph&, const std::string& line)> handleLine;
};

/// Serves `graph` (loaded from options.graphPath) until SIGINT or SIGTERM. Calls `ready` with
/// the page's URL once listening. Throws std::runtime_error when it cannot listen.
void serveStudio(Graph graph, const StudioOptions& options,
                 const std::function<void(const std::string& url)>& ready);

}  // namespace vaultgraph::server
