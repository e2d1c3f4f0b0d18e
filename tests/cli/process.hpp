// Runs the real vaultgraph binary for the CLI tests: arguments, standard input, and the
// captured exit code, stdout and stderr.
#pragma once

#include <string>
#include <vector>

namespace vaultgraph::test {

struct ProcessResult {
  int exitCode = -1;
  std::string out;
  std::string err;
};

/// Runs `VAULTGRAPH_CLI args...` with `input` on stdin.
ProcessResult runCli(const std::vector<std::string>& args, const std::string& input = "");

/// The source tree and the two small graphs most CLI tests run.
inline const std::string kRoot = VAULTGRAPH_SOURCE_DIR;
inline const std::string kExample = kRoot + "/graphs/arithmetic.json";
inline const std::string kTwo = kRoot + "/tests/data/cli/two_outputs.json";

std::string readFile(const std::string& path);
void writeFile(const std::string& path, const std::string& text);
/// A fresh empty directory under the system temp dir.
std::string makeTempDir();

}  // namespace vaultgraph::test

namespace vaultgraph::test {

/// `vaultgraph session GRAPH` as a live child process: one request line in, one reply out.
class SessionProcess {
 public:
  explicit SessionProcess(const std::string& graph);
  ~SessionProcess();
  SessionProcess(const SessionProcess&) = delete;
  SessionProcess& operator=(const SessionProcess&) = delete;
  /// Sends one line and returns the reply line (without the newline).
  std::string request(const std::string& line);
  /// Closes stdin and returns the exit code.
  int finish();

 private:
  int pid_ = -1, toChild_ = -1, fromChild_ = -1;
  std::string buffer_;
};

}  // namespace vaultgraph::test
