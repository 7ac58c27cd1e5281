#pragma once
// Typed configuration error (ARCHITECTURE.md: "plant/sim errors are typed exceptions carrying
// ... the config key path"). what() reads like a compiler diagnostic so editors can jump to it:
//   config/ehsa_reference.yaml:42:5: servovalve.rated_current_a: value -3 below minimum 0.001 (A)
#include <stdexcept>
#include <string>

namespace ehsa::sim {

class ConfigError : public std::runtime_error {
 public:
  // line and column are 1-based; 0 means "not known" (e.g. a --param override has no line)
  // and is left out of what().
  ConfigError(std::string file, int line, int column, std::string key_path, std::string message);

  const std::string& file() const noexcept { return file_; }
  int line() const noexcept { return line_; }
  int column() const noexcept { return column_; }
  const std::string& key_path() const noexcept { return key_path_; }
  const std::string& message() const noexcept { return message_; }

 private:
  std::string file_;
  int line_;
  int column_;
  std::string key_path_;
  std::string message_;
};

}  // namespace ehsa::sim
