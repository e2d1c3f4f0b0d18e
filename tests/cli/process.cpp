// Process helpers for the CLI tests (see process.hpp): fork/exec with files for the streams.
#include "process.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace vaultgraph::test {

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void writeFile(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::string makeTempDir() {
  std::string pattern =
      (std::filesystem::temp_directory_path() / "vaultgraph-test-XXXXXX").string();
  if (!mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
  return pattern;
}

ProcessResult runCli(const std::vector<std::string>& args, const std::string& input) {
  const std::string dir = makeTempDir();
  const std::string in = dir + "/stdin", out = dir + "/stdout", err = dir + "/stderr";
  writeFile(in, input);
  pid_t pid = fork();
  if (pid == 0) {
    int fdIn = open(in.c_str(), O_RDONLY);
    int fdOut = open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    int fdErr = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fdIn, 0);
    dup2(fdOut, 1);
    dup2(fdErr, 2);
    std::vector<char*> argv;
    std::string exe = VAULTGRAPH_CLI;
    argv.push_back(exe.data());
    std::vector<std::string> copy = args;
    for (std::string& a : copy)
      argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(exe.c_str(), argv.data());
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  ProcessResult r;
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = readFile(out);
  r.err = readFile(err);
  std::filesystem::remove_all(dir);
  return r;
}

}  // namespace vaultgraph::test

namespace vaultgraph::test {

SessionProcess::SessionProcess(const std::string& graph) {
  int in[2], out[2];
  if (pipe(in) != 0 || pipe(out) != 0) throw std::runtime_error("pipe failed");
  pid_ = fork();
  if (pid_ == 0) {
    dup2(in[0], 0);
    dup2(out[1], 1);
    close(in[1]);
    close(out[0]);
    std::string exe = VAULTGRAPH_CLI, cmd = "session", g = graph;
    char* argv[] = {exe.data(), cmd.data(), g.data(), nullptr};
    execv(exe.c_str(), argv);
    _exit(127);
  }
  close(in[0]);
  close(out[1]);
  toChild_ = in[1];
  fromChild_ = out[0];
}

SessionProcess::~SessionProcess() {
  if (pid_ > 0) finish();
}

std::string SessionProcess::request(const std::string& line) {
  std::string text = line + "\n";
  if (write(toChild_, text.data(), text.size()) != ssize_t(text.size()))
    throw std::runtime_error("write to session failed");
  while (buffer_.find('\n') == std::string::npos) {
    char chunk[4096];
    ssize_t n = read(fromChild_, chunk, sizeof chunk);
    if (n <= 0) throw std::runtime_error("session closed its output");
    buffer_.append(chunk, std::size_t(n));
  }
  std::size_t nl = buffer_.find('\n');
  std::string reply = buffer_.substr(0, nl);
  buffer_.erase(0, nl + 1);
  return reply;
}

int SessionProcess::finish() {
  if (toChild_ >= 0) close(toChild_);
  toChild_ = -1;
  int status = 0;
  waitpid(pid_, &status, 0);
  if (fromChild_ >= 0) close(fromChild_);
  fromChild_ = -1;
  pid_ = -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace vaultgraph::test
