// Output format names and lists (see output_formats.hpp).
#include "output_formats.hpp"

#include <algorithm>

namespace vaultgraph::cli {

std::vector<std::string> defaultFormats() {
  return {"json", "ply"};
}

std::optional<std::vector<std::string>> parseFormatList(const std::string& text,
                                                        std::string& error) {
  const std::vector<std::string> known(kOutputFormats.begin(), kOutputFormats.end());
  if (text == "all") return known;
  std::vector<std::string> chosen;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t comma = text.find(',', start);
    if (comma == std::string::npos) comma = text.size();
    const std::string name = text.substr(start, comma - start);
    start = comma + 1;
    if (std::find(known.begin(), known.end(), name) == known.end()) {
      std::string names;
      for (const std::string& k : known)
        names += k + ", ";
      error =
          "unknown format '" + name + "' (one of " + names + "or all)" + didYouMean(name, known);
      return std::nullopt;
    }
    if (std::find(chosen.begin(), chosen.end(), name) != chosen.end()) {
      error = "format '" + name + "' is listed twice";
      return std::nullopt;
    }
    chosen.push_back(name);
  }
  return chosen;
}

std::string formatOf(const ValueExport& e) {
  return e.extension.substr(0, e.extension.find('.'));
}

}  // namespace vaultgraph::cli
