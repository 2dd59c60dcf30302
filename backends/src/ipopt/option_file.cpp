#include "option_file.hpp"

#include <cctype>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace stride::backends {

bool read_ipopt_option_file(const std::string& path, std::vector<FileOption>& options,
                            std::string& error) {
  std::ifstream in(path);
  if (!in) {
    error = path + ": cannot be read";
    return false;
  }
  struct Token {
    std::string text;
    int line;
  };
  std::vector<Token> tokens;
  std::string line;
  for (int lineno = 1; std::getline(in, line); ++lineno) {
    if (!line.empty() && line.back() == '\r') line.pop_back();  // CRLF line ends
    // Option names and values are plain ASCII: a binary file is said to be one, not echoed.
    for (const char ch : line) {
      const unsigned char c = static_cast<unsigned char>(ch);
      if ((c < 0x20 && c != '\t') || c >= 0x7f) {
        char hex[8];
        std::snprintf(hex, sizeof hex, "0x%02x", c);
        error = path + ":" + std::to_string(lineno) + ": byte " + hex +
                " is not text (an Ipopt option file holds `name value` lines of plain text)";
        return false;
      }
    }
    std::size_t i = 0;
    while (i < line.size()) {
      const unsigned char c = static_cast<unsigned char>(line[i]);
      if (std::isspace(c)) {
        ++i;
      } else if (c == '#') {
        break;
      } else if (c == '"') {
        const std::size_t end = line.find('"', i + 1);
        if (end == std::string::npos) {
          error = path + ":" + std::to_string(lineno) + ": a quote that is not closed";
          return false;
        }
        tokens.push_back({line.substr(i + 1, end - i - 1), lineno});
        i = end + 1;
      } else {
        std::size_t end = i;
        while (end < line.size() && !std::isspace(static_cast<unsigned char>(line[end])) &&
               line[end] != '#')
          ++end;
        tokens.push_back({line.substr(i, end - i), lineno});
        i = end;
      }
    }
  }
  if (tokens.size() % 2 != 0) {
    error = path + ":" + std::to_string(tokens.back().line) + ": option '" + tokens.back().text +
            "' has no value";
    return false;
  }
  for (std::size_t k = 0; k < tokens.size(); k += 2) {
    options.push_back({tokens[k].text, parse_option_value(tokens[k + 1].text), tokens[k].line});
  }
  return true;
}

}  // namespace stride::backends
