// libFuzzer target: the YAML configuration reader (tmrrt_explore's --config, the nodelets'
// rosparam tree) must answer every input with a configuration or a ParamError naming the key,
// never a crash, a hang or another exception type.
#include <cstdint>
#include <string>

#include "tmrrt/assigner/pipeline_config.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const tmrrt::assigner::PipelineConfig c =
        tmrrt::assigner::pipelineConfigFromYamlString(text, "fuzz.yaml");
    // An accepted configuration must be valid and print back to YAML that loads again.
    c.exploration.validate();
    c.pipeline.validate();
    const tmrrt::assigner::ExplorationParams again =
        tmrrt::assigner::paramsFromYamlString(tmrrt::assigner::toYamlString(c.exploration));
    if (again.tmrrt.rp_dist != c.exploration.tmrrt.rp_dist) __builtin_trap();
  } catch (const tmrrt::assigner::ParamError&) {
  }
  return 0;
}
