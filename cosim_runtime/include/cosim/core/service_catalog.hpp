#pragma once
// The table of services: which executable runs each, its ports (name, wire type), its settings,
// and which inputs are direct feedthrough for given settings. The orchestrator builds the step
// graph from it; the participant runtime uses the same table to know in which phase of a step
// each input is needed, so the two can never disagree.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "cosim/core/settings.hpp"
#include "cosim/transport/transport.hpp"

namespace cosim {

struct Scenario;
struct ParticipantSpec;

const char* type_name(TypeId t);  // "CmgState", ...
// An event type is carried only when its value changes (a plan, a target), with a promise of
// the writer's next step in every sample (SampleHeader); every other data type is periodic: one
// sample per step. An event port never implies a grant or a done (step_roles).
constexpr bool is_event_type(TypeId t) {
  switch (t) {
#define COSIM_EVENT_CASE(Plain, id, idl, FIELDS, kind, shape) \
  case TypeId::id:                                            \
    return COSIM_WIRE_IS_EVENT_##kind;
    COSIM_DATA_TYPES(COSIM_EVENT_CASE)
#undef COSIM_EVENT_CASE
    default:
      return false;
  }
}

struct InputSpec {
  std::string name;
  TypeId type;
  bool required = true;
};

struct OutputSpec {
  std::string name;
  TypeId type;
};

enum class SettingKind { number, integer, boolean, string, duration, mapping, list };

struct SettingSpec {
  std::string key;
  SettingKind kind;
  std::string help;
};

struct ServiceSpec {
  std::string name;
  std::string executable;  // in <build>/bin
  std::string description;
  std::vector<InputSpec> inputs;
  std::vector<OutputSpec> outputs;
  std::vector<SettingSpec> settings;  // service-specific keys (besides service/role/inputs/dds)
  // Direct feedthrough: the input of step k is needed to compute the outputs of step k.
  // Inputs that are not feedthrough are needed only to finish step k (update).
  std::function<bool(const Settings& settings, const std::string& input)> feedthrough;
  // The recorder's inputs are the signals it records (`record:`), not a fixed list.
  bool records_signals = false;
  // Whether the service does work in update(k) (a plant integrates, the recorder writes). A
  // service without it finishes step k when it has published its outputs of step k, so its
  // done can be implied by a consumer's (see StepRoles in step_graph.hpp).
  bool has_update = false;
  // Checks the values of the service's settings (not only their keys), so that `cosim validate`
  // refuses what the service would refuse at start; throws ScenarioError naming the key. Empty:
  // the service checks its settings only when it starts.
  std::function<void(const Settings& settings, const Scenario& scenario)> check_settings = nullptr;
  // The sampling lags (ns, in (0, step_ns)) that this service needs on `input`: the producer
  // then sends, with its sample of step k, the value at t_k - lag (SampleHeader parts). A sensor
  // channel with a delay that is not a whole number of steps asks for its fractional part.
  std::function<std::vector<SimTimeNs>(const Settings& settings, const std::string& input,
                                       const Scenario& scenario)>
      sample_lags = nullptr;
  // Outputs that depend on the settings (replay_source: `outputs: {state: CmgState}`), used
  // instead of `outputs` when set. Throws ScenarioError naming the key.
  std::function<std::vector<OutputSpec>(const Settings& settings)> outputs_from_settings = nullptr;
  // Inputs that depend on the participant (python: its `inputs:` wiring, each of the wired
  // output's type), used instead of `inputs` when set. Throws ScenarioError naming the key.
  std::function<std::vector<InputSpec>(const ParticipantSpec& participant,
                                       const Scenario& scenario)>
      inputs_from_wiring = nullptr;
};

// The outputs of a participant of `service` with these settings.
std::vector<OutputSpec> outputs_of(const ServiceSpec& service, const Settings& settings);
// The inputs of `participant` (of `service`) in `scenario`.
std::vector<InputSpec> inputs_of(const ServiceSpec& service, const ParticipantSpec& participant,
                                 const Scenario& scenario);
// The data type called `name` ("CmgState", ...), or nothing.
std::optional<TypeId> data_type_named(const std::string& name);
// The periodic data types (one sample per step: what replay_source and python ports carry, not
// the event types), and their names as a list for error messages.
std::vector<TypeId> data_types();
std::string known_data_types();

const std::vector<ServiceSpec>& service_catalog();
const ServiceSpec* find_service(const std::string& name);
std::string known_services();  // "a, b, c" for error messages

}  // namespace cosim
