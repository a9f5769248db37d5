// libFuzzer target: the tools' YAML config reader (tools/cli/include/obscal/cli/yaml_config.h). The
// property: every input gives config items or CLI::ParseError (which the tool turns into exit 2);
// any other exception (YAML::TypedBadConversion from a nested list, say) or a crash is a bug.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "obscal/cli/yaml_config.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  obscal::cli::YamlConfig config;
  config.setValidKeys({"local", "global", "global-position", "bag", "local-topic", "time-offset-search", "json"});
  std::istringstream input(std::string(reinterpret_cast<const char*>(data), size));
  try {
    config.from_config(input);
  } catch (const CLI::ParseError&) {
  }
  return 0;
}
