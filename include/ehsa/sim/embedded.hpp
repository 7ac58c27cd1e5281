#pragma once
// Files of config/ compiled into the binary (cmake/EhsaEmbed.cmake generates the table), so the
// apps run with no arguments on the reference parameter set and scenarios.
#include <cstddef>
#include <string>
#include <string_view>

namespace ehsa::sim {

struct EmbeddedFile {
  const char* name;  ///< file name without directory, e.g. "ehsa_reference.yaml"
  const char* data;  ///< file bytes (not NUL-terminated as far as size is concerned)
  std::size_t size;  ///< bytes
};

// kEmbeddedFileCount entries, then one {nullptr, nullptr, 0} terminator.
extern const EmbeddedFile kEmbeddedFiles[];
extern const std::size_t kEmbeddedFileCount;

// Prefix under which error messages name an embedded file: "<builtin>/ehsa_reference.yaml".
inline constexpr std::string_view kBuiltinPrefix = "<builtin>/";

// Text of the embedded file `name` (e.g. "scenarios.yaml"); throws ConfigError if absent.
std::string_view embedded_file(std::string_view name);

}  // namespace ehsa::sim
