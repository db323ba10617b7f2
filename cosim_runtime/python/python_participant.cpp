#include "python_participant.hpp"

#include <pybind11/stl.h>

#include <cstdio>
#include <optional>

#include "cosim/core/data_type_dispatch.hpp"
#include "cosim/core/participant_runtime.hpp"
#include "cosim/core/service_main.hpp"
#include "python_callback.hpp"
#include "python_values.hpp"

namespace cosim::python {
namespace {

// YAML -> Python for the script's settings: numbers, booleans, strings, lists and mappings (a
// quoted scalar stays a string). Numbers go through yaml-cpp as in Settings::get_double, so a
// setting is the same double in a script as in a C++ service.
py::object to_python(const YAML::Node& n) {
  if (!n || n.IsNull()) return py::none();
  if (n.IsSequence()) {
    py::list l;
    for (const auto& e : n) l.append(to_python(e));
    return l;
  }
  if (n.IsMap()) {
    py::dict d;
    for (const auto& kv : n) d[py::str(kv.first.Scalar())] = to_python(kv.second);
    return d;
  }
  if (n.Tag() == "!") return py::str(n.Scalar());
  long long i = 0;
  if (YAML::convert<long long>::decode(n, i)) return py::int_(i);
  double d = 0;
  if (YAML::convert<double>::decode(n, d)) return py::float_(d);
  bool b = false;
  if (YAML::convert<bool>::decode(n, b)) return py::bool_(b);
  return py::str(n.Scalar());
}

struct PyInput {
  std::string name, type;
  std::function<py::object(StepIndex)> at;
  std::function<bool(StepIndex)> due;
};

struct PyOutput {
  std::string name, type;
  std::function<void(const StepContext&, py::handle)> publish;
};

// The last p.fail(): cosim.ConfigError carries its message to Python, this its location back
// to the runtime (a failed set-up is a bad configuration, exit 2, like a C++ service's).
std::optional<ScenarioError> g_config_error;
py::exception<ScenarioError>* g_config_error_type = nullptr;  // never freed: outlives finalize

class PyParticipant {
 public:
  explicit PyParticipant(ParticipantRuntime& rt) : rt_(&rt) {}
  ParticipantRuntime& rt() const { return *rt_; }

  py::dict settings() const {
    const YAML::Node n = rt_->settings().child("settings").node();
    return n && n.IsMap() ? py::reinterpret_borrow<py::dict>(to_python(n)) : py::dict();
  }

  PyInput input(const std::string& name) {
    for (const auto& i : inputs_of(rt_->service(), rt_->self(), rt_->scenario())) {
      if (i.name != name) continue;
      PyInput port{name, type_name(i.type), {}, {}};
      with_data_type(i.type, [&](auto v) {
        using T = decltype(v);
        Input<T>* in = nullptr;
        {
          py::gil_scoped_release release;  // DDS entity creation needs no Python
          in = &rt_->input<T>(name);
        }
        port.at = [in](StepIndex k) -> py::object {
          if (!in->due(k)) return py::none();
          return py::cast(in->at(k));
        };
        port.due = [in](StepIndex k) { return in->due(k); };
      });
      return port;
    }
    throw py::value_error("no input '" + name + "': the inputs of a python participant are " +
                          "its `inputs:` wiring (" + names(true) + ")");
  }

  PyOutput output(const std::string& name) {
    for (const auto& o : outputs_of(rt_->service(), rt_->settings())) {
      if (o.name != name) continue;
      PyOutput port{name, type_name(o.type), {}};
      with_data_type(o.type, [&](auto v) {
        using T = decltype(v);
        Output<T>* out = nullptr;
        {
          py::gil_scoped_release release;
          out = &rt_->output<T>(name);
        }
        port.publish = [out, what = "output '" + name + "'"](const StepContext& ctx,
                                                             py::handle value) {
          out->publish(ctx, value_from<T>(value, what));
        };
      });
      return port;
    }
    throw py::value_error("no output '" + name + "': the outputs of a python participant are " +
                          "its `outputs:` setting (" + names(false) + ")");
  }

  py::dict ports(bool inputs) const {
    py::dict d;
    if (inputs)
      for (const auto& i : inputs_of(rt_->service(), rt_->self(), rt_->scenario()))
        d[i.name.c_str()] = type_name(i.type);
    else
      for (const auto& o : outputs_of(rt_->service(), rt_->settings()))
        d[o.name.c_str()] = type_name(o.type);
    return d;
  }

 private:
  std::string names(bool inputs) const {
    std::string out;
    for (const auto& kv : ports(inputs))
      out += (out.empty() ? "" : ", ") + std::string(py::str(kv.first));
    return out.empty() ? "none" : out;
  }
  ParticipantRuntime* rt_;
};

int run_main(const py::function& configure, const std::string& about) {
  std::vector<std::string> args;
  for (const auto& a : py::module_::import("sys").attr("argv")) args.push_back(py::str(a));
  if (args.empty()) args.push_back("python");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const PyCallback setup(configure);
  const ServiceEntry entry{
      "python", about.empty() ? args.front() + ": a python participant" : about,
      [setup](ParticipantRuntime& rt) {
        py::gil_scoped_acquire gil;
        g_config_error.reset();
        try {
          setup.call([](const py::object&) {}, PyParticipant(rt));
        } catch (const std::runtime_error& e) {
          if (g_config_error) throw *g_config_error;
          throw ScenarioError(rt.settings().where("script"),
                              std::string("the script's set-up failed: ") + e.what());
        }
      }};
  py::gil_scoped_release release;  // the runtime's threads take it in the callbacks
  return service_main(static_cast<int>(args.size()), argv.data(), entry);
}

}  // namespace

void bind_participant(py::module_& m) {
  g_config_error_type = new py::exception<ScenarioError>(m, "ConfigError");
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ScenarioError& e) {
      g_config_error = e;
      PyErr_SetString(g_config_error_type->ptr(), e.what());
    }
  });

  py::class_<StepContext>(m, "StepContext", "The step a callback runs for: step, t, h (s).")
      .def(py::init([](StepIndex step, SimTimeNs t_ns, SimTimeNs step_ns) {
             return StepContext{step, t_ns, step_ns};
           }),
           py::arg("step"), py::arg("t_ns"), py::arg("step_ns"))
      .def_readonly("step", &StepContext::step)
      .def_readonly("t_ns", &StepContext::t_ns)
      .def_readonly("step_ns", &StepContext::step_ns)
      .def_property_readonly("t", &StepContext::t)
      .def_property_readonly("h", &StepContext::h)
      .def("__repr__", [](const StepContext& c) {
        return "StepContext(step=" + std::to_string(c.step) +
               ", t=" + std::string(py::repr(py::float_(c.t()))) + ")";
      });

  py::class_<PyInput>(m, "Input", "An input port: at(step) is its value of that step.")
      .def_readonly("name", &PyInput::name)
      .def_readonly("type", &PyInput::type)
      .def(
          "at", [](const PyInput& i, StepIndex k) { return i.at(k); }, py::arg("step"),
          "The value of step `step` (None when no sample is due then).")
      .def(
          "due", [](const PyInput& i, StepIndex k) { return i.due(k); }, py::arg("step"));

  py::class_<PyOutput>(m, "Output", "An output port: publish(ctx, value) sends its value.")
      .def_readonly("name", &PyOutput::name)
      .def_readonly("type", &PyOutput::type)
      .def(
          "publish",
          [](const PyOutput& o, const StepContext& ctx, const py::object& value) {
            o.publish(ctx, value);
          },
          py::arg("ctx"), py::arg("value"),
          "value: an instance of the port's type, a mapping of every field, or the numbers in "
          "field order (a list, a numpy array).");

  py::class_<PyParticipant>(m, "Participant", "This process's participant of the run.")
      .def_property_readonly("name", [](const PyParticipant& p) { return p.rt().name(); })
      .def_property_readonly("role", [](const PyParticipant& p) { return p.rt().self().role; })
      .def_property_readonly("scenario",
                             [](const PyParticipant& p) { return p.rt().scenario().name; })
      .def_property_readonly("steps", [](const PyParticipant& p) { return p.rt().config().steps; })
      .def_property_readonly("step_ns",
                             [](const PyParticipant& p) { return p.rt().config().step_ns; })
      .def_property_readonly(
          "h", [](const PyParticipant& p) { return to_seconds(p.rt().config().step_ns); })
      .def_property_readonly("seed", [](const PyParticipant& p) { return p.rt().config().seed; })
      .def_property_readonly("settings", &PyParticipant::settings,
                             "The scenario's `settings:` mapping of this participant, as a dict.")
      .def(
          "setting",
          [](const PyParticipant& p, const std::string& key, const py::object& fallback) {
            const py::dict d = p.settings();
            return d.contains(key) ? py::object(d[key.c_str()]) : fallback;
          },
          py::arg("key"), py::arg("default") = py::none())
      .def(
          "fail",
          [](const PyParticipant& p, const std::string& key, const std::string& message) {
            p.rt().settings().child("settings").fail(key, message);
          },
          py::arg("key"), py::arg("message"),
          "Raises cosim.ConfigError naming settings.KEY and where it is in the scenario.")
      .def_property_readonly("inputs", [](const PyParticipant& p) { return p.ports(true); })
      .def_property_readonly("outputs", [](const PyParticipant& p) { return p.ports(false); })
      .def("input", &PyParticipant::input, py::arg("name"))
      .def("output", &PyParticipant::output, py::arg("name"))
      .def(
          "on_outputs",
          [](PyParticipant& p, const py::function& f) {
            p.rt().on_outputs([cb = PyCallback(f)](const StepContext& ctx) { cb(ctx); });
            return f;
          },
          "f(ctx): compute and publish the outputs of step ctx.step (usable as a decorator).")
      .def(
          "on_update",
          [](PyParticipant& p, const py::function& f) {
            p.rt().on_update([cb = PyCallback(f)](const StepContext& ctx) { cb(ctx); });
            return f;
          },
          "f(ctx): advance internal state over the step, once every input of it is there.")
      .def("on_finish",
           [](PyParticipant& p, const py::function& f) {
             p.rt().on_finish([cb = PyCallback(f)] { cb(); });
             return f;
           })
      .def(
          "on_state",
          [](PyParticipant& p, const py::function& export_fn, const py::function& import_fn,
             std::uint32_t version) {
            p.rt().on_state(
                [cb = PyCallback(export_fn)] {
                  return cb.call([](const py::object& r) {
                    const std::string s = r.cast<py::bytes>();
                    return std::vector<std::uint8_t>(s.begin(), s.end());
                  });
                },
                [cb = PyCallback(import_fn)](const std::vector<std::uint8_t>& b) {
                  py::gil_scoped_acquire gil;
                  cb(py::bytes(reinterpret_cast<const char*>(b.data()), b.size()));
                },
                version);
          },
          py::arg("export"), py::arg("import_"), py::arg("version") = 1,
          "State handover at a swap or failover: export() -> bytes, import_(bytes).")
      .def("declare_memoryless", [](PyParticipant& p) { p.rt().declare_memoryless(); })
      .def(
          "report_event",
          [](PyParticipant& p, StepIndex step, const std::string& kind, const std::string& detail) {
            p.rt().report_event(step, kind, detail);
          },
          py::arg("step"), py::arg("kind"), py::arg("detail") = "");

  m.def("main", &run_main, py::arg("configure"), py::arg("about") = "",
        "Runs this script as a participant: reads --name, --run, --dds, --domain, "
        "--die-with-parent, --security from sys.argv (as every service executable), connects, "
        "calls configure(p) to declare ports and callbacks, steps until the run ends and returns "
        "the exit code (sys.exit(cosim.main(configure))).");
}

}  // namespace cosim::python
