// Opens a URL in the desktop's browser (`vaultgraph serve --open`).
#pragma once

#include <string>

namespace vaultgraph::cli {

/// The program that opens URLs: $BROWSER (the first entry of its colon-separated list, as
/// xdg-open and Python's webbrowser read it) when set, else `xdg-open`.
std::string urlOpener();

/// Starts urlOpener() with `url` as its one argument (no shell: nothing in the URL is
/// interpreted), its input and output on /dev/null, and returns at once; the opener is
/// reaped in the background. An opener that cannot start, or that exits non-zero, is a
/// warning on stderr: the caller goes on (the URL is printed already).
void openUrl(const std::string& url);

}  // namespace vaultgraph::cli
