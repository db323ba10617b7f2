#include "mcap_recording.hpp"

#include <nlohmann/json.hpp>

#include "cosim/core/protocol_topics.hpp"
#include "cosim/core/service_catalog.hpp"
#include "cosim/core/step_graph.hpp"
#include "idl_schemas.hpp"

namespace cosim::recording {

McapRecording::McapRecording(const std::string& path, const Scenario& scenario,
                             const RunConfig& config, const std::vector<std::string>& signals)
    : writer_(path, mcap::WriterOptions{}), steps_planned_(config.steps) {
  std::map<TypeId, std::uint16_t> schemas;
  nlohmann::json participants = nlohmann::json::array();
  for (const auto& p : scenario.participants)
    participants.push_back({{"name", p.name}, {"role", p.role}, {"service", p.service}});
  for (const auto& signal : signals) {
    const auto dot = signal.find('.');
    const std::string source = signal.substr(0, dot), port = signal.substr(dot + 1);
    const TypeId type = find_output(scenario, source, port)->type;
    auto it = schemas.find(type);
    if (it == schemas.end()) {
      const IdlSchema s = idl_schema(type);
      it = schemas.emplace(type, writer_.add_schema(s.name, "omgidl", std::string(s.text))).first;
    }
    const bool per_instance = scenario.members_of(scenario.find(source)->role).size() > 1;
    channels_[signal] =
        writer_.add_channel(it->second, signal, "cdr",
                            {{"dds_topic", topics::data(scenario.topic_owner(source), port)},
                             {"per_instance", per_instance ? "true" : "false"}});
  }
  writer_.add_attachment("scenario.yaml", "application/yaml", 0, 0, scenario.to_yaml());
  writer_.add_metadata("cosim.manifest", {{"scenario", config.scenario_name},
                                          {"scenario_file", config.scenario_origin},
                                          {"overrides", config.overrides},
                                          {"seed", std::to_string(config.seed)},
                                          {"step_ns", std::to_string(config.step_ns)},
                                          {"steps_planned", std::to_string(config.steps)},
                                          {"participants", participants.dump()},
                                          {"signals", nlohmann::json(signals).dump()}});
}

void McapRecording::step_done(StepIndex step) {
  last_step_ = step;
  ++steps_recorded_;
}

void McapRecording::finish() {
  if (writer_.finished()) return;
  writer_.add_metadata("cosim.recording",
                       {{"steps_recorded", std::to_string(steps_recorded_)},
                        {"last_step", std::to_string(last_step_)},
                        {"complete", steps_recorded_ == steps_planned_ ? "true" : "false"}});
  writer_.finish();
}

}  // namespace cosim::recording
