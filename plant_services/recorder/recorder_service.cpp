// cosim_recorder: a lock-step participant that writes every recorded signal, by its `format`
// setting (csv by default, mcap, or both):
//
// csv:  <out_dir>/SOURCE.PORT.csv, one row per step, flushed before each done the recorder
//       reports (every step in strict lock step, every window / 2 steps with a lookahead
//       window), so that a run that ends early keeps every completed step on disk: a step is
//       completed only once the recorder's done of it arrived. `flush_every: N` flushes every
//       N steps instead.
// mcap: <out_dir>/recording.mcap (mcap_recording.hpp): per signal a channel with the IDL
//       type as its omgidl schema, every sample as the XCDR1 bytes DDS carries it in, log
//       time = publish time = the step's simulated time.
//
// A write that fails (a full disk) fails the step: the recorder puts a `write_failed` event in
// the run's record and reports the step failed, so the orchestrator can neither complete the
// run nor exit 0 (see CsvSignalFile for why no row is ever torn). On the last step every file is
// flushed and fsynced (the MCAP file finished: summary and footer) before the recorder reports
// it done, so an error that a file system reports only at fsync or close still fails the run
// instead of vanishing at exit. A run that ends early (aborted, interrupted) finishes the MCAP
// file in the finish handler with every step recorded so far.
//
// A signal of a role with standbys (controller and controller_b sharing role `controller`) is
// recorded per instance, with a last column `shadow` (1 = published as a standby, not
// consumed); a step where that instance published nothing (a silent standby, or lost) has no
// row (and no MCAP message).
//
// An event signal (a plan, a target) has one row per new value, at the step it was sent; a
// plan's currents go to SOURCE.PORT.cells.csv in long form (see RecordedSignal).
#include <filesystem>
#include <memory>
#include <optional>
#include <type_traits>
#include <vector>

#include "cosim/core/csv_signal_file.hpp"
#include "cosim/core/data_type_dispatch.hpp"
#include "cosim/core/record_fields.hpp"
#include "cosim/core/recording_format.hpp"
#include "cosim/core/step_graph.hpp"
#include "cosim/service_registry/service_entries.hpp"
#include "mcap_recording.hpp"

namespace {

struct RecordedSignal {
  std::unique_ptr<cosim::CsvSignalFile> file;  // null without csv
  std::function<bool(cosim::StepIndex)> due;
  std::function<std::vector<double>(cosim::StepIndex)> values;
  std::function<void(cosim::StepIndex, cosim::SimTimeNs)> record_mcap;  // empty without mcap
  // TendonPlan: SOURCE.PORT.cells.csv, its open-loop currents in long form, one row per cell
  // (plan_id, cell, I1..I4), beside the plan's row in SOURCE.PORT.csv.
  std::unique_ptr<cosim::CsvSignalFile> cells_file;
  std::function<std::vector<std::vector<double>>(cosim::StepIndex)> cells;
};

// An event signal (a plan, a target) has a row only at the steps where a new value was sent
// (promise-only samples carry no value and are not recorded, in neither format).
template <class T>
RecordedSignal record_event_signal(cosim::ParticipantRuntime& rt, const std::string& signal,
                                   const std::filesystem::path& dir,
                                   const cosim::RecordingFormats& formats,
                                   cosim::recording::McapRecording* mcap) {
  auto& in = rt.event_signal_input<T>(signal);
  const std::string source = signal.substr(0, signal.find('.'));
  const bool per_instance = rt.scenario().members_of(rt.scenario().find(source)->role).size() > 1;
  RecordedSignal s;
  if (formats.csv) {
    auto names = cosim::RecordFields<T>::names();
    if (per_instance) names.push_back("shadow");  // as for periodic signals
    s.file = std::make_unique<cosim::CsvSignalFile>((dir / (signal + ".csv")).string(), names);
  }
  s.due = [&in](cosim::StepIndex k) { return in.changed(k); };
  s.values = [&in, per_instance](cosim::StepIndex k) {
    auto v = cosim::RecordFields<T>::values(*in.latest(k));
    if (per_instance) v.push_back(in.latest_header(k)->shadow ? 1.0 : 0.0);
    return v;
  };
  if constexpr (std::is_same_v<T, cosim::TendonPlan>) {
    if (formats.csv) {
      s.cells_file = std::make_unique<cosim::CsvSignalFile>(
          (dir / (signal + ".cells.csv")).string(),
          std::vector<std::string>{"plan_id", "cell", "I1", "I2", "I3", "I4"});
      s.cells = [&in](cosim::StepIndex k) {
        const cosim::TendonPlan& p = *in.latest(k);
        std::vector<std::vector<double>> rows;
        for (std::size_t c = 0; 4 * c + 3 < p.currents.size(); ++c)
          rows.push_back({p.plan_id, static_cast<double>(c), p.currents[4 * c],
                          p.currents[4 * c + 1], p.currents[4 * c + 2], p.currents[4 * c + 3]});
        return rows;
      };
    }
  }
  if (mcap) {
    const std::uint16_t channel = mcap->channel_of(signal);
    s.record_mcap = [&in, mcap, channel](cosim::StepIndex k, cosim::SimTimeNs t_ns) {
      mcap->write(channel, t_ns, cosim::Stamped<T>{*in.latest_header(k), *in.latest(k)});
    };
  }
  return s;
}

struct Recorder {
  std::vector<RecordedSignal> signals;
  std::unique_ptr<cosim::recording::McapRecording> mcap;
  void flush() {
    for (auto& s : signals) {
      if (s.file) s.file->flush();
      if (s.cells_file) s.cells_file->flush();
    }
  }
  std::int64_t flush_every = 0;  // 0: before each done
};

void configure(cosim::ParticipantRuntime& rt) {
  auto rec = std::make_shared<Recorder>();
  rec->flush_every = rt.settings().get_int("flush_every", 0);
  if (rt.settings().has("flush_every") && rec->flush_every < 1)
    rt.settings().fail("flush_every", "must be >= 1");
  const cosim::RecordingFormats formats = cosim::recording_formats(rt.settings());
  const std::filesystem::path dir = rt.config().out_dir.empty() ? "." : rt.config().out_dir;
  std::filesystem::create_directories(dir);
  const auto signals = cosim::recorded_signals(rt.scenario(), rt.self());
  if (formats.mcap)
    rec->mcap = std::make_unique<cosim::recording::McapRecording>(
        (dir / cosim::kMcapRecordingFile).string(), rt.scenario(), rt.config(), signals);
  for (const auto& signal : signals) {
    const auto dot = signal.find('.');
    const auto out =
        cosim::find_output(rt.scenario(), signal.substr(0, dot), signal.substr(dot + 1));
    cosim::with_data_type(out->type, [&](auto tag) {
      using T = decltype(tag);
      if constexpr (cosim::is_event_type(cosim::TypeIdOf<cosim::Stamped<T>>::value)) {
        rec->signals.push_back(record_event_signal<T>(rt, signal, dir, formats, rec->mcap.get()));
        return;
      }
      auto& in = rt.signal_input<T>(signal);
      const std::string source = signal.substr(0, dot);
      const bool per_instance =
          rt.scenario().members_of(rt.scenario().find(source)->role).size() > 1;
      RecordedSignal s;
      if (formats.csv) {
        auto names = cosim::RecordFields<T>::names();
        if (per_instance) names.push_back("shadow");
        s.file = std::make_unique<cosim::CsvSignalFile>((dir / (signal + ".csv")).string(), names);
      }
      s.due = [&in](cosim::StepIndex k) { return in.due(k); };
      s.values = [&in, per_instance](cosim::StepIndex k) {
        auto v = cosim::RecordFields<T>::values(in.at(k));
        if (per_instance) v.push_back(in.header_at(k).shadow ? 1.0 : 0.0);
        return v;
      };
      if (rec->mcap) {
        const std::uint16_t channel = rec->mcap->channel_of(signal);
        cosim::recording::McapRecording* mcap = rec->mcap.get();
        // Every part of the step's sample, part 0 first: each travelled as one DDS sample.
        s.record_mcap = [&in, mcap, channel](cosim::StepIndex k, cosim::SimTimeNs t_ns) {
          for (const auto& part : in.parts_at(k)) mcap->write(channel, t_ns, part);
        };
      }
      rec->signals.push_back(std::move(s));
    });
  }
  if (rec->mcap) rec->mcap->flush();  // the opening records are on disk before step 0
  const cosim::StepIndex last_step = rt.config().steps - 1;
  rt.on_update([rec, &rt, last_step](const cosim::StepContext& ctx) {
    try {
      // Signals in the scenario's order, parts in order: the same bytes whatever the
      // order the samples arrived in.
      for (auto& s : rec->signals) {
        if (!s.due(ctx.step)) continue;
        if (s.file) s.file->write_row(ctx.step, ctx.t_ns, s.values(ctx.step));
        if (s.cells_file)
          for (const auto& row : s.cells(ctx.step))
            s.cells_file->write_row(ctx.step, ctx.t_ns, row);
        if (s.record_mcap) s.record_mcap(ctx.step, ctx.t_ns);
      }
      if (rec->mcap) rec->mcap->step_done(ctx.step);
      if (ctx.step == last_step) {
        for (auto& s : rec->signals) {
          if (s.file) s.file->sync();
          if (s.cells_file) s.cells_file->sync();
        }
        if (rec->mcap) rec->mcap->finish();
      } else if (rec->flush_every > 0 && (ctx.step + 1) % rec->flush_every == 0) {
        rec->flush();
      }
    } catch (const cosim::CsvWriteError& e) {
      rt.report_event(ctx.step, "write_failed", e.what());
      throw;
    } catch (const cosim::mcap::McapWriteError& e) {
      rt.report_event(ctx.step, "write_failed", e.what());
      throw;
    }
  });
  if (rec->flush_every == 0)
    rt.on_before_done([rec, &rt](cosim::StepIndex k) {
      try {
        rec->flush();
      } catch (const cosim::CsvWriteError& e) {
        rt.report_event(k, "write_failed", e.what());
        throw;
      }
    });
  rt.on_finish([rec] {
    // Every file gets its chance to be written out; the first error is the one reported.
    std::optional<std::runtime_error> first;
    for (auto& s : rec->signals) {
      try {
        if (s.file) s.file->sync();
        if (s.cells_file) s.cells_file->sync();
      } catch (const cosim::CsvWriteError& e) {
        if (!first) first = e;
      }
    }
    try {
      if (rec->mcap) rec->mcap->finish();  // no-op when the last step finished it
    } catch (const cosim::mcap::McapWriteError& e) {
      if (!first) first = e;
    }
    if (first) throw *first;
  });
}

}  // namespace

namespace cosim::services {

const ServiceEntry& recorder() {
  static const ServiceEntry entry{
      "recorder",
      "cosim_recorder: writes each recorded signal to SOURCE.PORT.csv and/or recording.mcap",
      configure,
      /*check_by_set_up=*/false};
  return entry;
}

}  // namespace cosim::services
