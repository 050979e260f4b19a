// load_config on arbitrary bytes: the YAML configuration of the whole stack (--config). A
// configuration it accepts must print (print_config) as YAML that loads back to the same text.

#include "config/stack_config.hpp"
#include "config/yaml_config.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace config = strata::apps::config;
  const std::string path = strata::fuzz::input_file("yaml_config", "config.yaml", data, size);
  config::StackConfig loaded;
  try {
    config::load_config(path, loaded);
  } catch (const config::ConfigError&) {
    return 0;
  }
  const std::string printed = config::print_config(loaded);
  config::StackConfig again;
  try {
    config::apply_yaml(printed, "printed", [&](config::Visitor& v) { config::visit(v, again); });
  } catch (const config::ConfigError& e) {
    strata::fuzz::broken(std::string("print_config gave YAML that does not load: ") + e.what());
  }
  if (config::print_config(again) != printed) {
    strata::fuzz::broken("print_config of the reloaded configuration differs");
  }
  return 0;
}
