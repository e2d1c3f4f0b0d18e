// `vaultgraph serve --open`: starts the desktop's URL opener ($BROWSER or xdg-open) on the
// studio's URL without a shell and without waiting for it; failures are warnings.
#include "open_url.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cstdlib>
#include <cstring>
#include <iostream>
#include <thread>
#include <vector>

extern char** environ;

namespace vaultgraph::cli {

std::string urlOpener() {
  const char* browser = std::getenv("BROWSER");
  if (browser != nullptr) {
    const std::string first = std::string(browser).substr(0, std::string(browser).find(':'));
    if (!first.empty()) return first;
  }
  return "xdg-open";
}

void openUrl(const std::string& url) {
  const std::string opener = urlOpener();
  posix_spawn_file_actions_t io;
  posix_spawn_file_actions_init(&io);
  posix_spawn_file_actions_addopen(&io, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&io, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&io, 1, 2);
  std::string program = opener, argument = url;
  std::vector<char*> argv = {program.data(), argument.data(), nullptr};
  pid_t pid = 0;
  const int failed = posix_spawnp(&pid, opener.c_str(), &io, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&io);
  if (failed != 0) {
    std::cerr << "warning: could not open " << url << ": cannot start '" << opener
              << "': " << std::strerror(failed) << " (set $BROWSER to a browser)" << std::endl;
    return;
  }
  std::thread([pid, url, opener] {
    int status = 0;
    if (waitpid(pid, &status, 0) != pid) return;
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return;
    std::cerr << "warning: '" << opener << "' could not open " << url << " ("
              << (WIFEXITED(status) ? "exit " + std::to_string(WEXITSTATUS(status))
                                    : "signal " + std::to_string(WTERMSIG(status)))
              << ")" << std::endl;
  }).detach();
}

}  // namespace vaultgraph::cli
