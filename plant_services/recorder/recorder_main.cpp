// cosim_recorder: a lock-step participant that writes every recorded signal to
// <out_dir>/SOURCE.PORT.csv, one row per step, flushed every `flush_every` steps (default 1), so
// that a run that ends early keeps every completed step on disk.
//
// A write that fails (a full disk) fails the step: the recorder puts a `write_failed` event in
// the run's record and reports the step failed, so the orchestrator can neither complete the
// run nor exit 0 (see CsvSignalFile for why no row is ever torn). On the last step every file is
// flushed and fsynced before the recorder reports it done, so an error that a file system
// reports only at fsync or close still fails the run instead of vanishing at exit.
//
// A signal of a role with standbys (controller and controller_b sharing role `controller`) is
// recorded per instance, with a last column `shadow` (1 = published as a standby, not
// consumed); a step where that instance published nothing (a silent standby, or lost) has no
// row.
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "cosim/core/csv_signal_file.hpp"
#include "cosim/core/data_type_dispatch.hpp"
#include "cosim/core/record_fields.hpp"
#include "cosim/core/service_main.hpp"
#include "cosim/core/step_graph.hpp"

namespace {

struct RecordedSignal {
  std::unique_ptr<cosim::CsvSignalFile> file;
  std::function<bool(cosim::StepIndex)> due;
  std::function<std::vector<double>(cosim::StepIndex)> values;
};

struct Recorder {
  std::vector<RecordedSignal> signals;
  std::int64_t flush_every = 1;
};

void configure(cosim::ParticipantRuntime& rt) {
  auto rec = std::make_shared<Recorder>();
  rec->flush_every = rt.settings().get_int("flush_every", 1);
  if (rec->flush_every < 1) rt.settings().fail("flush_every", "must be >= 1");
  const std::filesystem::path dir = rt.config().out_dir.empty() ? "." : rt.config().out_dir;
  std::filesystem::create_directories(dir);
  for (const auto& signal : cosim::recorded_signals(rt.scenario(), rt.self())) {
    const auto dot = signal.find('.');
    const cosim::OutputSpec* out =
        cosim::find_output(rt.scenario(), signal.substr(0, dot), signal.substr(dot + 1));
    cosim::with_data_type(out->type, [&](auto tag) {
      using T = decltype(tag);
      auto& in = rt.signal_input<T>(signal);
      const std::string source = signal.substr(0, dot);
      const bool per_instance =
          rt.scenario().members_of(rt.scenario().find(source)->role).size() > 1;
      auto names = cosim::RecordFields<T>::names();
      if (per_instance) names.push_back("shadow");
      RecordedSignal s;
      s.file = std::make_unique<cosim::CsvSignalFile>((dir / (signal + ".csv")).string(), names);
      s.due = [&in](cosim::StepIndex k) { return in.due(k); };
      s.values = [&in, per_instance](cosim::StepIndex k) {
        auto v = cosim::RecordFields<T>::values(in.at(k));
        if (per_instance) v.push_back(in.header_at(k).shadow ? 1.0 : 0.0);
        return v;
      };
      rec->signals.push_back(std::move(s));
    });
  }
  const cosim::StepIndex last_step = rt.config().steps - 1;
  rt.on_update([rec, &rt, last_step](const cosim::StepContext& ctx) {
    try {
      for (auto& s : rec->signals)
        if (s.due(ctx.step)) s.file->write_row(ctx.step, ctx.t_ns, s.values(ctx.step));
      if (ctx.step == last_step)
        for (auto& s : rec->signals) s.file->sync();
      else if ((ctx.step + 1) % rec->flush_every == 0)
        for (auto& s : rec->signals) s.file->flush();
    } catch (const cosim::CsvWriteError& e) {
      rt.report_event(ctx.step, "write_failed", e.what());
      throw;
    }
  });
  rt.on_finish([rec] {
    // Every file gets its chance to be written out; the first error is the one reported.
    std::optional<cosim::CsvWriteError> first;
    for (auto& s : rec->signals) {
      try {
        s.file->sync();
      } catch (const cosim::CsvWriteError& e) {
        if (!first) first = e;
      }
    }
    if (first) throw *first;
  });
}

}  // namespace

int main(int argc, char** argv) {
  return cosim::service_main(argc, argv, "recorder",
                             "cosim_recorder: writes each recorded signal to SOURCE.PORT.csv",
                             configure);
}
