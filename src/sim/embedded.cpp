#include "ehsa/sim/embedded.hpp"

#include "ehsa/sim/config_error.hpp"

namespace ehsa::sim {

std::string_view embedded_file(std::string_view name) {
  for (std::size_t i = 0; i < kEmbeddedFileCount; ++i) {
    if (name == kEmbeddedFiles[i].name) {
      return std::string_view(kEmbeddedFiles[i].data, kEmbeddedFiles[i].size);
    }
  }
  throw ConfigError(std::string(kBuiltinPrefix) + std::string(name), 0, 0, "",
                    "no such built-in file");
}

}  // namespace ehsa::sim
