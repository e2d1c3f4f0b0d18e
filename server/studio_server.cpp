// The studio server on Boost.Beast (see studio_server.hpp and docs/architecture.md for the
// choice of library).
#include "studio_server.hpp"

#include <atomic>
#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <chrono>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include "array_message.hpp"
#include "graph_description.hpp"
#include "static_files.hpp"
#include "vaultgraph/engine/thread_heap.hpp"

namespace vaultgraph::server {

namespace {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = asio::ip::tcp;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

/// The smallest "part_bytes" of a binary get (the first part holds the header's length).
constexpr long long kMinPartBytes = 1024;

std::string dumpJson(const json& j) {
  return j.dump(-1, ' ', false, json::error_handler_t::replace);
}

json errorReply(const json& id, const std::string& message) {
  return {{"id", id}, {"ok", false}, {"error", json::array({makeDiagnostic(message).toJson()})}};
}

json diagnosticsJson(const std::vector<Diagnostic>& diagnostics) {
  json e = json::array();
  for (const Diagnostic& d : diagnostics)
    e.push_back(d.toJson());
  return e;
}

/// The one thread that touches the Graph: jobs run in arrival order.
class GraphWorker {
 public:
  explicit GraphWorker(Graph graph) : graph_(std::move(graph)), thread_([this] { loop(); }) {}
  ~GraphWorker() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stopping_ = true;
    }
    graph_.cancel();
    wake_.notify_one();
    thread_.join();
  }
  void post(std::function<void(Graph&)> job) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      jobs_.push_back(std::move(job));
    }
    wake_.notify_one();
  }
  void cancel() { graph_.cancel(); }  // an atomic flag: safe from any thread

 private:
  void loop() {
    for (;;) {
      std::function<void(Graph&)> job;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        wake_.wait(lock, [this] { return stopping_ || !jobs_.empty(); });
        if (stopping_) return;
        job = std::move(jobs_.front());
        jobs_.pop_front();
      }
      job(graph_);
    }
  }
  Graph graph_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::function<void(Graph&)>> jobs_;
  bool stopping_ = false;
  std::thread thread_;
};

class Studio;

/// One WebSocket client. Lives on the network thread; its outgoing messages queue up and are
/// written one at a time.
class Client : public std::enable_shared_from_this<Client> {
 public:
  Client(tcp::socket socket, Studio& studio, int id)
      : ws_(std::move(socket)), studio_(studio), id_(id) {}
  void start(http::request<http::string_body> upgrade);
  /// Queues `message`; a binary one with partBytes > 0 goes as consecutive binary messages
  /// of at most partBytes each (the first one at least the header; the page asks for none:
  /// without DevTools attached chromium receives one message faster, docs/performance.md).
  /// Nothing else is written between the parts of one message.
  void send(std::string message, bool binary = false, std::size_t partBytes = 0) {
    if (closed_) return;
    const bool wasIdle = outgoing_.empty();
    auto bytes = std::make_shared<std::string>(std::move(message));
    const std::size_t part = binary && partBytes > 0 ? partBytes : bytes->size();
    // the first part holds at least the header (array_message.hpp: its length, then it), so
    // that the receiver reads "message_bytes" from it
    std::uint32_t headerLength = 0;
    if (binary && bytes->size() >= 4) std::memcpy(&headerLength, bytes->data(), 4);
    std::size_t begin = 0;
    do {
      const std::size_t size = std::min(
          begin == 0 ? std::max<std::size_t>(part, 4 + headerLength) : part, bytes->size() - begin);
      outgoing_.push_back({bytes, begin, size, binary});
      begin += size;
    } while (begin < bytes->size());
    if (wasIdle) writeNext();
  }
  int id() const { return id_; }

 private:
  struct Outgoing {  // bytes [begin, begin + size) of a message, or a part of it
    std::shared_ptr<std::string> bytes;
    std::size_t begin, size;
    bool binary;
  };
  void readNext();
  void onMessage();
  void writeNext();
  void drop();

  websocket::stream<beast::tcp_stream> ws_;
  beast::flat_buffer buffer_;
  std::deque<Outgoing> outgoing_;
  Studio& studio_;
  int id_;
  bool closed_ = false;
};

class Studio {
 public:
  Studio(Graph graph, const StudioOptions& options)
      : options_(options),
        acceptor_(ioc_),
        watchTimer_(ioc_),
        signals_(ioc_, SIGINT, SIGTERM),
        worker_(std::move(graph)) {
    worker_.post([this](Graph& g) {
      g.setProgressHandler([this](const std::string& node, double fraction,
                                  const std::string& message) {
        broadcast(
            {{"push", "progress"}, {"node", node}, {"fraction", fraction}, {"message", message}});
      });
    });
    fileStamp_ = stampOf(options_.graphPath);
  }

  void run(const std::function<void(const std::string&)>& ready) {
    tcp::endpoint endpoint(asio::ip::make_address(options_.host), options_.port);
    acceptor_.open(endpoint.protocol());
    acceptor_.set_option(asio::socket_base::reuse_address(true));
    acceptor_.bind(endpoint);
    acceptor_.listen();
    const unsigned short port = acceptor_.local_endpoint().port();
    const std::string host =
        options_.host.find(':') != std::string::npos ? "[" + options_.host + "]" : options_.host;
    ready("http://" + host + ":" + std::to_string(port) + "/");
    signals_.async_wait([this](const beast::error_code&, int) { ioc_.stop(); });
    accept();
    watch();
    ioc_.run();
  }

  const StudioOptions& options() const { return options_; }
  asio::io_context& ioc() { return ioc_; }

  void connected(const std::shared_ptr<Client>& client) {
    clients_.insert(client);
    std::weak_ptr<Client> weak = client;
    worker_.post([this, weak](Graph& g) {
      json hello = {{"push", "hello"}, {"client", 0}, {"graph", describeGraph(g.spec())}};
      onNetwork([weak, hello]() mutable {
        if (auto c = weak.lock()) {
          hello["client"] = c->id();
          c->send(dumpJson(hello));
        }
      });
    });
  }
  void disconnected(const std::shared_ptr<Client>& client) { clients_.erase(client); }

  /// A text message from `client` (network thread).
  void request(const std::shared_ptr<Client>& client, std::string text) {
    json parsed = json::parse(text, nullptr, false);
    const json id = parsed.is_object() && parsed.contains("id") ? parsed["id"] : json();
    const std::string op = parsed.is_object() && parsed.value("op", json()).is_string()
                               ? parsed["op"].get<std::string>()
                               : "";
    if (op == "cancel") {  // must not wait behind the evaluation it cancels
      ++cancelEpoch_;      // nor let the evaluations queued behind it start the work again
      worker_.cancel();
      client->send(dumpJson({{"id", id}, {"ok", true}}));
      return;
    }
    const bool binary = op == "get" && parsed.value("binary", false) == true &&
                        parsed.value("output", json()).is_string();
    // "part_bytes": N, the binary reply in messages of at most N bytes (checked in binaryGet)
    const json part = binary ? parsed.value("part_bytes", json()) : json();
    const std::size_t partBytes = part.is_number_integer() && part.get<long long>() >= kMinPartBytes
                                      ? part.get<std::size_t>()
                                      : 0;
    std::weak_ptr<Client> weak = client;
    const int from = client->id();
    const std::uint64_t epoch = cancelEpoch_;
    const Clock::time_point received = Clock::now();
    worker_.post([this, weak, from, text = std::move(text), parsed = std::move(parsed), id, op,
                  binary, partBytes, epoch, received](Graph& g) {
      std::string reply;
      bool isBinary = false;
      if ((op == "get" || op == "metric") && epoch != cancelEpoch_) {
        reply = dumpJson(errorReply(id, "cancelled before it was evaluated"));
      } else if (binary) {
        std::tie(reply, isBinary) = binaryGet(g, parsed, id, received);
      } else {
        reply = options_.handleLine(g, text);
      }
      json changed;
      if ((op == "set" || op == "reload") &&
          json::parse(reply, nullptr, false).value("ok", false)) {
        changed = {{"push", "changed"}, {"by", from}, {"op", op}};
        if (op == "set") {
          changed["param"] = parsed["param"];
          changed["value"] = parsed["value"];
        } else {
          changed["graph"] = describeGraph(g.spec());
        }
      }
      onNetwork([this, weak, reply = std::move(reply), isBinary, partBytes, changed]() mutable {
        if (auto c = weak.lock()) c->send(std::move(reply), isBinary, partBytes);
        if (!changed.is_null()) broadcast(changed);
      });
    });
  }

  void broadcastNow(const std::string& message) {
    for (const auto& c : clients_)
      c->send(message);
  }
  /// From any thread.
  void broadcast(const json& message) {
    onNetwork([this, text = dumpJson(message)] { broadcastNow(text); });
  }

 private:
  template <class F>
  void onNetwork(F&& f) {
    asio::post(ioc_, std::forward<F>(f));
  }

  /// The metrics the node type publishes about the port `outputOrPort` names ({} if none).
  static json metricsOf(const GraphSpec& spec, const std::string& outputOrPort, const Value& v) {
    PortRef ref;
    if (auto it = spec.outputs.find(outputOrPort); it != spec.outputs.end()) {
      ref = it->second;
    } else {
      const std::size_t dot = outputOrPort.find('.');
      ref = {outputOrPort.substr(0, dot),
             dot == std::string::npos ? "" : outputOrPort.substr(dot + 1)};
    }
    json metrics = json::object();
    if (const NodeSpec* node = spec.findNode(ref.node))
      for (const MetricSpec& m : node->type->metrics)
        if (m.port == ref.port) metrics[m.name] = m.extract(v);
    return metrics;
  }

  /// {"op":"get","output":X,"binary":true}: the value's arrays as one binary message
  /// (array_message.hpp); a value without arrays gets the ordinary JSON reply. "arrays":
  /// [NAMES] sends only those arrays; "arrays":false only the type and metrics (the page
  /// checks the outputs it does not draw without fetching them). "known": {NAME: DIGEST}
  /// leaves out the arrays the page already has, "known_xy": {NAME: XY_DIGEST} sends only the
  /// z column of a points array whose x and y the page has; "sparse": true sends an array
  /// that is mostly zero rows as its other rows; "float32": [NAMES] sends those float64
  /// arrays as float32 (what the page draws with); "part_bytes": N sends the message
  /// in parts of at most N bytes (Client::send); "timing": true adds the server's time
  /// ({"queued_ms", "evaluate_ms", "metrics_ms", "pack_ms"}: waiting for the graph worker,
  /// evaluating, the metrics, packing the arrays up to the header; the rest of the round trip
  /// is writing the message, sending and receiving).
  static std::pair<std::string, bool> binaryGet(Graph& g, const json& request, const json& id,
                                                Clock::time_point received) {
    try {
      const json select = request.value("arrays", json(true));
      std::map<std::string, std::string> known, knownXy;
      for (const auto& [key, digests] : {std::pair{"known", &known}, {"known_xy", &knownXy}}) {
        const json given = request.value(key, json::object());
        if (given.is_object())
          for (const auto& [name, digest] : given.items())
            if (digest.is_string()) (*digests)[name] = digest.get<std::string>();
        if (!given.is_object() || digests->size() != given.size())
          return {dumpJson(errorReply(id, "\"" + std::string(key) +
                                              "\" must be an object of array names to digests")),
                  false};
      }
      const json part = request.value("part_bytes", json());
      if (!part.is_null() && !(part.is_number_integer() && part.get<long long>() >= kMinPartBytes))
        return {dumpJson(errorReply(
                    id, "\"part_bytes\" must be an integer >= " + std::to_string(kMinPartBytes))),
                false};
      std::vector<std::string> asFloat32;
      const json narrowed = request.value("float32", json::array());
      if (narrowed.is_array())
        for (const json& name : narrowed)
          if (name.is_string()) asFloat32.push_back(name.get<std::string>());
      if (!narrowed.is_array() || asFloat32.size() != narrowed.size())
        return {dumpJson(errorReply(id, "\"float32\" must be a list of array names")), false};
      const bool timing = request.value("timing", false) == true;
      const json sparse = request.value("sparse", json(false));
      if (!sparse.is_boolean())
        return {dumpJson(errorReply(id, "\"sparse\" must be true or false")), false};
      std::vector<std::string> only;
      if (select.is_array()) {
        for (const json& name : select)
          if (name.is_string()) only.push_back(name.get<std::string>());
        if (only.size() != select.size() || only.empty())
          return {dumpJson(errorReply(id,
                                      "\"arrays\" must be false, true or a non-empty list "
                                      "of array names")),
                  false};
      } else if (!select.is_boolean()) {
        return {dumpJson(errorReply(id, "\"arrays\" must be false, true or a list of array names")),
                false};
      }
      const Clock::time_point started = Clock::now();
      ValuePtr v = g.evaluate(request["output"].get<std::string>());
      const Clock::time_point evaluated = Clock::now();
      json reply = {{"id", id}, {"ok", true}, {"type", std::string(v->typeName())}};
      reply["metrics"] = metricsOf(g.spec(), request["output"].get<std::string>(), *v);
      const Clock::time_point measured = Clock::now();
      if (timing)
        reply["timing"] = {{"queued_ms", milliseconds(started - received)},
                           {"evaluate_ms", milliseconds(evaluated - started)},
                           {"metrics_ms", milliseconds(measured - evaluated)}};
      if (select == json(false)) return {dumpJson(reply), false};
      if (auto* arrays = dynamic_cast<const ArrayValue*>(v.get()))
        return {arrayMessage(reply, *arrays, only, known, knownXy, sparse.get<bool>(), asFloat32),
                true};
      reply["value"] = v->toJson();
      return {dumpJson(reply), false};
    } catch (const DiagnosticError& e) {
      return {dumpJson({{"id", id}, {"ok", false}, {"error", diagnosticsJson(e.diagnostics())}}),
              false};
    } catch (const std::exception& e) {
      return {dumpJson(errorReply(id, e.what())), false};
    }
  }

  static double milliseconds(Clock::duration d) {
    return std::chrono::duration<double, std::milli>(d).count();
  }

  void accept();

  struct Stamp {
    std::filesystem::file_time_type time{};
    std::uintmax_t size = 0;
    bool operator!=(const Stamp& o) const { return time != o.time || size != o.size; }
  };
  static Stamp stampOf(const std::string& path) {
    std::error_code ec;
    Stamp s;
    s.time = std::filesystem::last_write_time(path, ec);
    s.size = ec ? 0 : std::filesystem::file_size(path, ec);
    return s;
  }

  /// Live file: a save of the graph file reloads it (caches kept); a broken save reports
  /// located errors and keeps the last good graph (Graph::reload). A change is reloaded once
  /// the file has stayed the same for one more period: a save that is still being written
  /// (truncated, then written) is not read half-way.
  void watch() {
    watchTimer_.expires_after(std::chrono::milliseconds(options_.watchMilliseconds));
    watchTimer_.async_wait([this](const beast::error_code& ec) {
      if (ec) return;
      const Stamp now = stampOf(options_.graphPath);
      if (now != fileStamp_) {
        fileStamp_ = now;
        changePending_ = true;
      } else if (changePending_) {
        changePending_ = false;
        worker_.post([this](Graph& g) {
          json push = {{"push", "reload"}};
          try {
            g.reload();
            push["ok"] = true;
            push["graph"] = describeGraph(g.spec());
          } catch (const DiagnosticError& e) {
            push["ok"] = false;
            push["error"] = diagnosticsJson(e.diagnostics());
          } catch (const std::exception& e) {
            push["ok"] = false;
            push["error"] = json::array({makeDiagnostic(e.what()).toJson()});
          }
          broadcast(push);
        });
      }
      watch();
    });
  }

  StudioOptions options_;
  asio::io_context ioc_{1};
  tcp::acceptor acceptor_;
  asio::steady_timer watchTimer_;
  asio::signal_set signals_;
  std::set<std::shared_ptr<Client>> clients_;
  Stamp fileStamp_;
  bool changePending_ = false;  ///< the file changed at the last check; reload if it stays so
  int nextClient_ = 1;
  std::atomic<std::uint64_t> cancelEpoch_{0};  // cancels so far (network thread writes)
  GraphWorker worker_;                         // last: joins its thread before the rest goes

  friend class HttpConnection;
};

/// One HTTP connection: static files, or the upgrade to a WebSocket at /ws.
class HttpConnection : public std::enable_shared_from_this<HttpConnection> {
 public:
  HttpConnection(tcp::socket socket, Studio& studio)
      : stream_(std::move(socket)), studio_(studio) {}
  void readNext() {
    parser_.emplace();
    parser_->header_limit(16 * 1024);
    parser_->body_limit(64 * 1024);
    stream_.expires_after(std::chrono::seconds(30));
    http::async_read(
        stream_, buffer_, *parser_,
        [self = shared_from_this()](beast::error_code ec, std::size_t) { self->onRequest(ec); });
  }

 private:
  void onRequest(beast::error_code ec) {
    if (ec == http::error::end_of_stream || ec == beast::error::timeout ||
        ec == asio::error::operation_aborted || ec == asio::error::connection_reset) {
      stream_.socket().shutdown(tcp::socket::shutdown_both, ec);
      return;
    }
    if (ec) {  // malformed or too large: 400, then close
      respond(http::status::bad_request, "text/plain", "bad request: " + ec.message() + "\n", 11,
              false);
      return;
    }
    http::request<http::string_body> req = parser_->release();
    if (websocket::is_upgrade(req)) {
      if (req.target() != "/ws" || !sameOrigin(req)) {
        respond(http::status::forbidden, "text/plain", "forbidden\n", req.version(), false);
        return;
      }
      stream_.expires_never();
      auto client =
          std::make_shared<Client>(stream_.release_socket(), studio_, studio_.nextClient_++);
      client->start(std::move(req));
      return;
    }
    if (req.method() != http::verb::get && req.method() != http::verb::head) {
      respond(http::status::method_not_allowed, "text/plain", "only GET\n", req.version(),
              req.keep_alive());
      return;
    }
    std::optional<StaticFile> file =
        resolveStaticFile(studio_.options().webRoot, std::string(req.target()));
    if (!file) {
      respond(http::status::not_found, "text/plain", "not found\n", req.version(),
              req.keep_alive());
      return;
    }
    std::ifstream in(file->path, std::ios::binary);
    std::ostringstream body;
    body << in.rdbuf();
    respond(http::status::ok, file->contentType,
            req.method() == http::verb::head ? std::string() : body.str(), req.version(),
            req.keep_alive());
  }

  /// Refuses WebSocket upgrades from pages of other sites (a page elsewhere must not drive a
  /// local studio): an Origin, when sent, must name the Host the request went to.
  static bool sameOrigin(const http::request<http::string_body>& req) {
    auto origin = req.find(http::field::origin);
    if (origin == req.end()) return true;
    const std::string value(origin->value());
    const std::string host(req[http::field::host]);
    return value == "http://" + host || value == "https://" + host;
  }

  void respond(http::status status, const std::string& type, std::string body, unsigned version,
               bool keepAlive) {
    auto res = std::make_shared<http::response<http::string_body>>(status, version);
    res->set(http::field::server, "vaultgraph");
    res->set(http::field::content_type, type);
    res->set(http::field::cache_control, "no-store");
    res->set("X-Content-Type-Options", "nosniff");
    res->keep_alive(keepAlive);
    res->body() = std::move(body);
    res->prepare_payload();
    http::async_write(
        stream_, *res,
        [self = shared_from_this(), res, keepAlive](beast::error_code ec, std::size_t) {
          if (!ec && keepAlive) return self->readNext();
          self->stream_.socket().shutdown(tcp::socket::shutdown_send, ec);
        });
  }

  beast::tcp_stream stream_;
  beast::flat_buffer buffer_;
  std::optional<http::request_parser<http::string_body>> parser_;
  Studio& studio_;
};

void Studio::accept() {
  acceptor_.async_accept([this](beast::error_code ec, tcp::socket s) {
    if (!ec) {
      // Replies are several messages (JSON, then typed arrays): without TCP_NODELAY, Nagle's
      // algorithm holds the next one until the client's delayed ACK, up to 40 ms on Linux.
      s.set_option(tcp::no_delay(true), ec);
      std::make_shared<HttpConnection>(std::move(s), *this)->readNext();
    }
    accept();
  });
}

void Client::start(http::request<http::string_body> upgrade) {
  ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
  ws_.read_message_max(studio_.options().maxMessageBytes * 16);
  ws_.auto_fragment(false);  // a reply is one frame: chromium reassembles 4 KiB frames slowly
  ws_.async_accept(upgrade, [self = shared_from_this()](beast::error_code ec) {
    if (ec) return;
    self->studio_.connected(self);
    self->readNext();
  });
}

void Client::readNext() {
  ws_.async_read(buffer_, [self = shared_from_this()](beast::error_code ec, std::size_t) {
    if (ec) return self->drop();  // closed, reset, or beyond the hard limit (1009)
    self->onMessage();
    self->readNext();
  });
}

void Client::onMessage() {
  const bool binary = ws_.got_binary();
  std::string text = beast::buffers_to_string(buffer_.data());
  buffer_.consume(buffer_.size());
  const std::size_t limit = studio_.options().maxMessageBytes;
  if (binary) {
    send(dumpJson(errorReply(nullptr, "requests are text messages (JSON), not binary")));
  } else if (text.size() > limit) {
    send(dumpJson(errorReply(nullptr, "request of " + std::to_string(text.size()) +
                                          " bytes is over the limit of " + std::to_string(limit) +
                                          " bytes")));
  } else if (text.find_first_not_of(" \t\r\n") != std::string::npos) {
    studio_.request(shared_from_this(), std::move(text));
  }
}

void Client::writeNext() {
  const Outgoing& next = outgoing_.front();
  ws_.binary(next.binary);
  std::shared_ptr<std::string> bytes = next.bytes;  // alive until written
  ws_.async_write(asio::buffer(bytes->data() + next.begin, next.size),
                  [self = shared_from_this(), bytes](beast::error_code ec, std::size_t) {
                    if (ec) return self->drop();
                    self->outgoing_.pop_front();
                    if (!self->outgoing_.empty()) self->writeNext();
                  });
}

void Client::drop() {
  if (closed_) return;
  closed_ = true;
  studio_.disconnected(shared_from_this());
}

}  // namespace

void serveStudio(Graph graph, const StudioOptions& options,
                 const std::function<void(const std::string& url)>& ready) {
  shareHeapWithThreads();  // the graph worker's values on the huge-page heap (thread_heap.hpp)
  Studio studio(std::move(graph), options);
  studio.run(ready);
}

}  // namespace vaultgraph::server
