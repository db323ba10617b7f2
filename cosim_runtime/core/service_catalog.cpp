#include "cosim/core/service_catalog.hpp"

#include "cosim/core/channel_settings.hpp"
#include "cosim/core/fmu_settings.hpp"
#include "cosim/core/python_service_spec.hpp"
#include "cosim/core/record_fields.hpp"
#include "cosim/core/recording_format.hpp"
#include "cosim/core/scenario.hpp"
#include "cosim/core/service_file.hpp"

namespace cosim {
namespace {

// The periodic data types of the list (cosim/types/wire_types.hpp), the ones a port is declared
// with by name (replay_source's outputs, a service file's ports).
#define COSIM_PERIODIC_ID(Plain, id, idl, FIELDS, kind, shape) \
  COSIM_WIRE_IF_PERIODIC_##kind(TypeId::id, )
constexpr TypeId kDataTypes[] = {COSIM_DATA_TYPES(COSIM_PERIODIC_ID)};
#undef COSIM_PERIODIC_ID

bool never(const Settings&, const std::string&) { return false; }
bool always(const Settings&, const std::string&) { return true; }
// A channel holds its first input until the first sample arrives (y[k] = u[0] for k < d, see
// plant_services/channels/model/delay_line.hpp), so its output of step 0 needs its input of
// step 0: it is declared feedthrough whatever the delay. Only a plant breaks a loop.

// The impairments every channel takes (cosim/core/channel_settings.hpp).
std::vector<SettingSpec> channel_settings(const std::string& noise_fields,
                                          std::vector<SettingSpec> extra = {}) {
  std::vector<SettingSpec> s = {
      {"delay", SettingKind::string,
       "transport delay, any duration (e.g. 12.5ms), or 'replay FILE' (a draws log)"},
      {"delay_steps", SettingKind::integer, "delay in whole steps (shorthand for delay)"},
      {"buffer", SettingKind::duration,
       "longest delay held (default 1024 steps); later samples are dropped (late)"},
      {"buffer_steps", SettingKind::integer, "buffer in steps"},
      {"jitter", SettingKind::mapping,
       "{distribution: uniform, min, max} | {distribution: normal, mean, std} | "
       "{distribution: exponential, mean, offset} | {distribution: empirical, file}"},
      {"loss", SettingKind::mapping,
       "{model: bernoulli, p} | {model: gilbert_elliott, p_good_to_bad, p_bad_to_good, "
       "loss_good, loss_bad}"},
      {"on_loss", SettingKind::string, "hold (default) | zero"},
      {"noise_std", SettingKind::number,
       "white Gaussian noise: a number (on " + noise_fields + ") or {FIELD: std}"},
      {"bias", SettingKind::number, "a number (every field) or {FIELD: bias}"},
      {"quantization", SettingKind::number, "LSB: a number (every field) or {FIELD: lsb}"},
      {"saturation", SettingKind::list, "[lo, hi] (every field) or {FIELD: [lo, hi]}"}};
  s.insert(s.end(), extra.begin(), extra.end());
  return s;
}

template <class Out>
std::function<void(const Settings&, const Scenario&)> channel_check(
    ChannelKind kind, std::vector<std::string> noise_fields) {
  return [kind, noise_fields](const Settings& s, const Scenario& sc) {
    parse_channel_settings(s, sc, channel_fields<Out>(noise_fields), kind);
  };
}

// A sensor channel whose delay is not a whole number of steps samples its input between steps.
template <class Out>
std::function<std::vector<SimTimeNs>(const Settings&, const std::string&, const Scenario&)>
sensor_lags(std::vector<std::string> noise_fields) {
  return [noise_fields](const Settings& s, const std::string&, const Scenario& sc) {
    const ChannelSettings c =
        parse_channel_settings(s, sc, channel_fields<Out>(noise_fields), ChannelKind::sensor);
    const SimTimeNs lag = sensor_sampling_lag(c, sc.step_ns);
    return lag > 0 ? std::vector<SimTimeNs>{lag} : std::vector<SimTimeNs>{};
  };
}

void check_tendon_sensor(const Settings& s, const Scenario& sc) {
  channel_check<TendonArmState>(ChannelKind::sensor, {"theta", "phi", "psi"})(s, sc);
  const std::string v = s.get_string("velocity", "measured");
  if (v != "measured" && v != "backward_difference")
    s.fail("velocity",
           "unknown velocity source '" + v + "' (known: measured, backward_difference)");
}

void check_tendon_planner(const Settings& s, const Scenario&) {
  const std::string method = s.get_string("planner", "fast");
  if (method != "fast" && method != "memo" && method != "table")
    s.fail("planner", "unknown planner method '" + method + "' (known: fast, memo, table)");
  if (method != "table")
    for (const char* key : {"table", "gain_table"})
      if (s.has(key)) s.fail(key, "is read only with planner: table");
  if (s.get_duration("planning_delay", 0) < 0) s.fail("planning_delay", "must be >= 0");
  const std::string promise = s.get_string("promise", "ahead");
  if (promise != "ahead" && promise != "step")
    s.fail("promise", "unknown promise '" + promise + "' (known: ahead, step)");
}

// tendon_target_schedule: each entry a mapping with `at` and angles, later than the one before
// and on a later step (TargetSchedule, which the service builds, holds the same rules).
void check_target_schedule(const Settings& s, const Scenario& sc) {
  if (!s.has("schedule"))
    s.fail("schedule", "missing: a list [{at: 0s, alpha: 30, beta: 45, psi: 0}, ...]");
  const std::vector<Settings> entries = s.child_list("schedule");
  if (entries.empty()) s.fail("schedule", "has no target");
  SimTimeNs previous_at = -1;
  StepIndex previous_step = -1;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const Settings& e = entries[i];
    for (const auto& key : e.keys())
      if (key != "at" && key != "alpha" && key != "beta" && key != "psi" && key != "theta" &&
          key != "phi")
        e.fail(key, "is not a key of a scheduled target (at, alpha, beta, psi | theta, phi, psi)");
    if (!e.has("at")) e.fail("at", "missing: the time of this target (e.g. at: 1.5s)");
    const SimTimeNs at = e.get_duration("at", 0);
    if (at < 0) e.fail("at", "must be >= 0");
    if (i > 0 && at <= previous_at)
      e.fail("at",
             "entry " + std::to_string(i) + " is not later than entry " + std::to_string(i - 1));
    const StepIndex step = (at + sc.step_ns - 1) / sc.step_ns;
    if (step == previous_step)
      e.fail("at", "entries " + std::to_string(i - 1) + " and " + std::to_string(i) +
                       " fall on the same step " + std::to_string(step));
    previous_at = at;
    previous_step = step;
  }
}

// One recording.mcap per run directory: a second recorder writing it would clobber the first.
void check_recorder(const Settings& s, const Scenario& sc) {
  // What the recorder's set-up refuses (recorder_service.cpp), here since validate does not run
  // that set-up (it creates the run's files).
  if (s.has("flush_every") && s.get_int("flush_every", 0) < 1)
    s.fail("flush_every", "must be >= 1, got " + s.get_string("flush_every", ""));
  if (!recording_formats(s).mcap) return;
  int writers = 0;
  for (const auto& p : sc.participants) {
    const ServiceSpec* svc = find_service(p.service);
    if (svc && svc->records_signals && recording_formats(p.settings).mcap) ++writers;
  }
  if (writers > 1)
    s.fail("format", "asks for " + std::string(kMcapRecordingFile) + " in " +
                         std::to_string(writers) +
                         " recorders; only one recorder of a run may write it");
}

// replay_source (`cosim replay`): `outputs: {PORT: TYPE}` and `files: {PORT: CSV}`, one file
// per output, every output a data type.
std::vector<OutputSpec> replay_source_outputs(const Settings& s) {
  std::vector<OutputSpec> out;
  const Settings outs = s.child("outputs");
  if (!s.has("outputs") || !outs.node().IsMap() || outs.keys().empty())
    s.fail("outputs", "must map each output port to its data type, e.g. {state: CmgState}");
  for (const auto& port : outs.keys()) {
    const std::string type = outs.get_string(port, "");
    const auto t = data_type_named(type);
    if (!t) outs.fail(port, "unknown data type '" + type + "' (known: " + known_data_types() + ")");
    out.push_back({port, *t});
  }
  return out;
}

void check_replay_source(const Settings& s, const Scenario&) {
  const Settings files = s.child("files");
  for (const auto& o : replay_source_outputs(s))
    if (files.get_string(o.name, "").empty())
      s.fail("files",
             "has no recorded CSV for output '" + o.name + "' (files: {" + o.name + ": PATH.csv})");
}

std::vector<ServiceSpec> build_catalog() {
  const std::vector<std::string> cmg_angles = {"theta_x", "theta_y", "theta_z"};
  const std::vector<std::string> tendon_angles = {"theta", "phi", "psi"};
  const std::vector<std::string> cmg_u = {"u1", "u2", "u3"};
  const std::vector<std::string> tendon_i = {"I1", "I2", "I3", "I4"};
  return {
      {"cmg_plant",
       "cmg_plant",
       "NASA CR-66904 control moment gyro + platform, integrated by CVODE",
       {{"command", TypeId::cmg_command, true}, {"disturbance", TypeId::cmg_disturbance, false}},
       {{"state", TypeId::cmg_state}, {"saturation", TypeId::cmg_saturation}},
       {{"model", SettingKind::string,
         "simplified (eq. 23) | nonlinear (eqs. 110-112) | gimbal_inertia (eqs. 16-18)"},
        {"limits", SettingKind::boolean,
         "enforce the actuator limits of section IV-D (default true)"},
        {"initial_state", SettingKind::mapping, "theta_x, theta_x_dot, ... (rad, rad/s)"},
        {"cvode", SettingKind::mapping, "rtol, atol, max_steps"}},
       never,
       false,
       true},
      {"cmg_sensor",
       "cmg_sensor",
       "CMG state -> measurement through an impaired channel (delay, jitter, loss, noise, bias, "
       "quantization, saturation)",
       {{"state", TypeId::cmg_state, true}},
       {{"measurement", TypeId::cmg_measurement}, {"draws", TypeId::channel_draw}},
       channel_settings("theta_x, theta_y, theta_z"),
       always,
       false,
       false,
       channel_check<CmgMeasurement>(ChannelKind::sensor, cmg_angles),
       sensor_lags<CmgMeasurement>(cmg_angles)},
      {"cmg_actuator",
       "cmg_actuator",
       "CMG command -> command through an impaired channel (delay, jitter, loss, ...)",
       {{"command", TypeId::cmg_command, true}},
       {{"command", TypeId::cmg_command}, {"draws", TypeId::channel_draw}},
       channel_settings("u1, u2, u3"),
       always,
       false,
       false,
       channel_check<CmgCommand>(ChannelKind::actuator, cmg_u),
       nullptr},
      {"cmg_time_optimal",
       "cmg_time_optimal",
       "suboptimal time-optimal law, eqs. (38)-(41) with (26), (27)",
       {{"measurement", TypeId::cmg_measurement, true}},
       {{"command", TypeId::cmg_command}},
       {{"alpha", SettingKind::number, "gimbal-rate bound, rad/s (default pi/36)"},
        {"denominator", SettingKind::string,
         "eq. (38) denominator: derived 2(a - e sgn x) (default) | as_printed 2a - e sgn x"}},
       always},
      {"cmg_outer_gimbal",
       "cmg_outer_gimbal",
       "outer-gimbal z-axis bang-bang law, section IV-C (u1 = u2 = 0)",
       {{"measurement", TypeId::cmg_measurement, true}},
       {{"command", TypeId::cmg_command}},
       {{"beta", SettingKind::number, "outer-gimbal acceleration bound, rad/s^2 (0.1745)"}},
       always},
      {"cmg_time_energy",
       "cmg_time_energy",
       "time + energy law with a dead zone, section IV-E",
       {{"measurement", TypeId::cmg_measurement, true}},
       {{"command", TypeId::cmg_command}},
       {{"alpha", SettingKind::number, "gimbal-rate bound, rad/s (default pi/36)"},
        {"k_bar", SettingKind::number, "energy weighting k_bar, s/(ft-lb) (0 = time-optimal)"}},
       always},
      {"cmg_polar",
       "cmg_polar",
       "polar-coordinate law, section IV-G, tables A-1 / A-2",
       {{"measurement", TypeId::cmg_measurement, true}},
       {{"command", TypeId::cmg_command}},
       {{"alpha", SettingKind::number, "control bound, rad/s (default pi/36)"},
        {"region", SettingKind::string, "square (default) | circular control region"},
        {"table", SettingKind::string, "general (Table A-2, default) | reduced (Table A-1)"}},
       always},
      {"cmg_disturbance",
       "cmg_disturbance",
       "step / ramp / sine torques on the platform (ft-lb)",
       {},
       {{"torque", TypeId::cmg_disturbance}},
       {{"preset", SettingKind::string, "step25 | ramp5t | sin_pi | sin_4pi | sin_10pi"},
        {"kind", SettingKind::string, "step | ramp | sine | none"},
        {"axis", SettingKind::string, "x | y | z"},
        {"magnitude", SettingKind::number, "step: torque (ft-lb)"},
        {"slope", SettingKind::number, "ramp: ft-lb/s"},
        {"amplitude", SettingKind::number, "sine: ft-lb"},
        {"omega", SettingKind::number, "sine: rad/s"},
        {"start", SettingKind::duration, "time the disturbance begins (default 0)"}},
       never},
      {"tendon_plant",
       "tendon_plant",
       "MIT AI Memo 617 tendon arm (full 6-state or reduced 4-state model), CVODE",
       {{"command", TypeId::tendon_command, true}},
       {{"state", TypeId::tendon_state}, {"outputs", TypeId::tendon_outputs}},
       {{"model", SettingKind::string, "full (default) | reduced"},
        {"input", SettingKind::string, "current (default) | voltage (appendix F)"},
        {"initial_state", SettingKind::mapping, "theta, phi, psi, theta_dot, ... (rad, rad/s)"},
        {"parameters", SettingKind::mapping, "any appendix G parameter, e.g. {m: 0.5}"},
        {"cvode", SettingKind::mapping, "rtol, atol, max_steps"},
        {"on_domain_violation", SettingKind::string, "stop (default) | continue"}},
       never,
       false,
       true},
      {"tendon_constant_current",
       "tendon_constant_current",
       "constant motor currents [I1, I2, I3, I4] (the Table 2-1 input)",
       {},
       {{"command", TypeId::tendon_command}},
       {{"currents", SettingKind::list, "[I1, I2, I3, I4] in A (default [0, 4, 0, 4])"}},
       never},
      {"tendon_lqr_regulator",
       "tendon_lqr_regulator",
       "LQR regulator at a target, u = u_f - G dx (AI Memo 617 eq. 6.3, chapter 5)",
       {{"state", TypeId::tendon_state, true}},
       {{"command", TypeId::tendon_command}},
       {{"target", SettingKind::mapping, "{alpha, beta, psi} in deg or {theta, phi, psi} in rad"},
        {"k", SettingKind::number, "sum of the steady-state currents (A, default 7, eq. 5.14)"},
        {"rho", SettingKind::number, "R = rho I (default 0.2)"},
        {"u_max", SettingKind::number, "current bound (A, default 4.4)"}},
       always},
      {"tendon_two_phase",
       "tendon_two_phase",
       "two-phase controller: open-loop time-optimal move, then the LQR of eq. (6.3) (AI Memo "
       "617 chapter 6)",
       {{"state", TypeId::tendon_state, true}},
       {{"command", TypeId::tendon_command}},
       {{"mode", SettingKind::string,
         "online (plan + design for the exact target at start, default) | table (the memo's "
         "coarse regions, section 6.2-6.3)"},
        {"target", SettingKind::mapping, "{alpha, beta, psi} in deg or {theta, phi, psi} in rad"},
        {"planner", SettingKind::string,
         "time-optimal planner: fast (Gauss-Newton, default) | memo (the memo's conjugate "
         "gradient)"},
        {"table", SettingKind::string,
         "table mode: trajectory table file (tendon_design); absent: built at start"},
        {"gain_table", SettingKind::string,
         "table mode: gain table file (tendon_design); absent: built at start"},
        {"k", SettingKind::number, "sum of the steady-state currents (A, default 7, eq. 5.14)"},
        {"rho", SettingKind::number, "R = rho I (default 0.2)"},
        {"u_max", SettingKind::number, "current bound (A, default 4.4)"}},
       always},
      {"tendon_planner",
       "tendon_planner",
       "time-optimal planner as a process: a TendonPlan (open loop, then the LQR of eq. 6.3) per "
       "target, from the arm's state when the target arrives (AI Memo 617 chapters 3-6)",
       {{"state", TypeId::tendon_state, true}, {"target", TypeId::tendon_target, false}},
       {{"plan", TypeId::tendon_plan}},
       {{"target", SettingKind::mapping,
         "without a target input: the set-point planned at t = 0, {alpha, beta, psi} in deg or "
         "{theta, phi, psi} in rad"},
        {"planner", SettingKind::string,
         "time-optimal planner: fast (Gauss-Newton, default) | memo (the memo's conjugate "
         "gradient) | table (the memo's tables, sections 6.2-6.4: moves from upright rest "
         "only)"},
        {"table", SettingKind::string,
         "planner: table: trajectory table file (tendon_design); absent: built at start"},
        {"gain_table", SettingKind::string,
         "planner: table: gain table file (tendon_design); absent: built at start"},
        {"planning_delay", SettingKind::duration,
         "simulated time from a target to its plan (default 0; rounded up to whole steps)"},
        {"promise", SettingKind::string,
         "ahead (default: the port is quiet between plans) | step (a promise-only sample every "
         "step, for comparison)"},
        {"k", SettingKind::number, "sum of the steady-state currents (A, default 7, eq. 5.14)"},
        {"rho", SettingKind::number, "R = rho I (default 0.2)"},
        {"u_max", SettingKind::number, "current bound (A, default 4.4)"}},
       always,
       false,
       false,
       check_tendon_planner},
      {"tendon_plan_executor",
       "tendon_plan_executor",
       "runs TendonPlans: phase 1 open loop from the plan's start, then the LQR of eq. (6.3) "
       "with the plan's u_f and G; holds a target until the first plan (AI Memo 617 6.4)",
       {{"state", TypeId::tendon_state, true}, {"plan", TypeId::tendon_plan, true}},
       {{"command", TypeId::tendon_command}},
       {{"hold", SettingKind::mapping,
         "target held by the LQR until the first plan arrives (default upright, "
         "{theta: 0, phi: 0, psi: 0})"},
        {"k", SettingKind::number,
         "hold regulator: sum of the steady-state currents (A, default 7)"},
        {"rho", SettingKind::number, "hold regulator: R = rho I (default 0.2)"},
        {"u_max", SettingKind::number, "current bound (A, default 4.4)"}},
       always},
      {"tendon_target_schedule",
       "tendon_target_schedule",
       "set-point commands at given times: a TendonTarget at each `at` (an event port)",
       {},
       {{"target", TypeId::tendon_target}},
       {{"schedule", SettingKind::list,
         "[{at: 0s, alpha: 30, beta: 45, psi: 0}, {at: 1.5s, ...}] (deg, or theta/phi/psi in "
         "rad)"}},
       never,
       false,
       false,
       check_target_schedule},
      {"tendon_sensor",
       "tendon_sensor",
       "tendon arm state -> measurement through an impaired channel; velocities measured or by "
       "backward differences (AI Memo 617 7.2, 1b)",
       {{"state", TypeId::tendon_state, true}},
       {{"measurement", TypeId::tendon_state}, {"draws", TypeId::channel_draw}},
       channel_settings("theta, phi, psi", {{"velocity", SettingKind::string,
                                             "measured (default) | backward_difference"}}),
       always,
       false,
       false,
       check_tendon_sensor,
       sensor_lags<TendonArmState>(tendon_angles)},
      {"tendon_actuator",
       "tendon_actuator",
       "tendon arm currents -> currents through an impaired channel (delay, jitter, loss, ...)",
       {{"command", TypeId::tendon_command, true}},
       {{"command", TypeId::tendon_command}, {"draws", TypeId::channel_draw}},
       channel_settings("I1, I2, I3, I4"),
       always,
       false,
       false,
       channel_check<TendonArmCommand>(ChannelKind::actuator, tendon_i),
       nullptr},
      {"replay_source",
       "cosim_replay_source",
       "publishes the rows of recorded CSVs as its outputs, one row per step (cosim replay)",
       {},
       {},
       {{"outputs", SettingKind::mapping, "PORT: TYPE for each output, e.g. {state: CmgState}"},
        {"files", SettingKind::mapping, "PORT: the recorded SOURCE.PORT.csv it publishes"}},
       never,
       false,
       false,
       check_replay_source,
       nullptr,
       replay_source_outputs},
      // An FMI 2.0 co-simulation FMU (docs/fmu.md). Its inputs are the plant convention, a
      // command and an optional disturbance (both optional: an FMU may take neither); its
      // outputs are declared in the scenario, as replay_source's. No direct feedthrough: the
      // outputs of step k are read at t_k, before the step's doStep.
      {"fmu",
       "cosim_fmu",
       "an FMI 2.0 co-simulation FMU, stepped with fmi2DoStep (ports mapped to its variables)",
       {{"command", TypeId::cmg_command, false}, {"disturbance", TypeId::cmg_disturbance, false}},
       {},
       {{"fmu", SettingKind::string,
         "PATH.fmu (relative to the scenario's directory, else to <build>/fmu/)"},
        {"outputs", SettingKind::mapping, "PORT: TYPE for each output, e.g. {state: CmgState}"},
        {"variables", SettingKind::mapping,
         "PORT: {FIELD: VARIABLE}, the FMU variable of each field (default: the field's name)"},
        {"parameters", SettingKind::mapping, "VARIABLE: number, set before initialization"}},
       never,
       false,
       true,
       check_fmu_settings,
       nullptr,
       fmu_outputs},
      {"recorder",
       "cosim_recorder",
       "writes every recorded signal to SOURCE.PORT.csv and/or recording.mcap in the run "
       "directory",
       {},
       {},
       {{"record", SettingKind::list, "signals to record, e.g. [plant.state]; default all"},
        {"flush_every", SettingKind::integer,
         "flush the CSVs every N steps (default: before each done it reports)"},
        {"format", SettingKind::string,
         "csv (default: SOURCE.PORT.csv) | mcap (recording.mcap) | both"}},
       never,
       true,
       true,
       check_recorder},
      python_service_spec(),
  };
}

}  // namespace

const char* type_name(TypeId t) {
  switch (t) {
#define COSIM_PROTOCOL_NAME(Plain, id) \
  case TypeId::id:                     \
    return #Plain;
#define COSIM_DATA_NAME(Plain, id, idl, FIELDS, kind, shape) \
  case TypeId::id:                                           \
    return #Plain;
    COSIM_PROTOCOL_TYPES(COSIM_PROTOCOL_NAME)
    COSIM_DATA_TYPES(COSIM_DATA_NAME)
#undef COSIM_DATA_NAME
#undef COSIM_PROTOCOL_NAME
  }
  return "?";
}

std::vector<OutputSpec> outputs_of(const ServiceSpec& service, const Settings& settings) {
  return service.outputs_from_settings ? service.outputs_from_settings(settings) : service.outputs;
}

std::vector<InputSpec> inputs_of(const ServiceSpec& service, const ParticipantSpec& participant,
                                 const Scenario& scenario) {
  return service.inputs_from_wiring ? service.inputs_from_wiring(participant, scenario)
                                    : service.inputs;
}

std::vector<TypeId> data_types() { return {std::begin(kDataTypes), std::end(kDataTypes)}; }

std::string known_data_types() {
  std::string known;
  for (const TypeId d : kDataTypes)
    known += (known.empty() ? "" : ", ") + std::string(type_name(d));
  return known;
}

std::optional<TypeId> data_type_named(const std::string& name) {
  for (const TypeId t : kDataTypes)
    if (name == type_name(t)) return t;
  return std::nullopt;
}

// The framework's own entries, then those of the service files (service_file.hpp): a service
// brought in from its own folder. A file may not redefine a service.
std::vector<ServiceSpec> full_catalog() {
  std::vector<ServiceSpec> all = build_catalog();
  for (auto& f : load_service_files()) {
    for (const auto& known : all)
      if (known.name == f.spec.name)
        throw ScenarioError(SourceLocation{f.path, 0, 0},
                            "service '" + f.spec.name +
                                "' is already in the catalog (a service file may not redefine a "
                                "service)");
    all.push_back(std::move(f.spec));
  }
  return all;
}

const std::vector<ServiceSpec>& service_catalog() {
  static const std::vector<ServiceSpec> catalog = full_catalog();
  return catalog;
}

const ServiceSpec* find_service(const std::string& name) {
  for (const auto& s : service_catalog())
    if (s.name == name) return &s;
  return nullptr;
}

std::string known_services() {
  std::string out;
  for (const auto& s : service_catalog()) out += (out.empty() ? "" : ", ") + s.name;
  return out;
}

}  // namespace cosim
