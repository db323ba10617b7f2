// cosim_replay_source: publishes recorded CSV rows as its outputs, row k at step k, each output
// typed as the recording's signal was (`outputs: {state: CmgState}`, `files: {state: PATH}`).
// `cosim replay` puts one in place of every participant but the one it runs live. The rows are
// the recorder's `%.17g`, which strtod reads back to the same doubles, so the samples are the
// ones the recorded run carried. Open loop: nothing it publishes depends on its (absent)
// inputs.
#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "cosim/core/data_type_dispatch.hpp"
#include "cosim/core/record_fields.hpp"
#include "cosim/service_registry/service_entries.hpp"

namespace {

// The rows of a recorded CSV whose header is `step,t,<fields>`, by step; every step from 0 to
// the last row present. Throws std::runtime_error naming the file and line.
std::vector<std::vector<double>> read_rows(const std::string& path,
                                           const std::vector<std::string>& fields) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read the recorded signal " + path);
  std::string line;
  std::string expected = "step,t";
  for (const auto& f : fields) expected += "," + f;
  if (!std::getline(in, line) || line != expected)
    throw std::runtime_error(path + ": header is '" + line + "', expected '" + expected + "'");
  std::vector<std::vector<double>> rows;
  int lineno = 1;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty()) continue;
    std::vector<double> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) {
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(cell.c_str(), &end);  // subnormals too (ERANGE is fine)
      if (cell.empty() || *end != '\0')
        throw std::runtime_error(path + ":" + std::to_string(lineno) + ": not a number: '" + cell +
                                 "'");
      cells.push_back(v);
    }
    if (cells.size() != fields.size() + 2)
      throw std::runtime_error(path + ":" + std::to_string(lineno) + ": " +
                               std::to_string(cells.size()) + " columns, header has " +
                               std::to_string(fields.size() + 2));
    if (cells[0] != static_cast<double>(rows.size()))
      throw std::runtime_error(path + ":" + std::to_string(lineno) + ": step " +
                               std::to_string(static_cast<long long>(cells[0])) + " where step " +
                               std::to_string(rows.size()) +
                               " was expected (a replayed signal needs a row for every step)");
    rows.emplace_back(cells.begin() + 2, cells.end());
  }
  return rows;
}

void configure(cosim::ParticipantRuntime& rt) {
  auto publishers = std::make_shared<std::vector<std::function<void(const cosim::StepContext&)>>>();
  const cosim::Settings files = rt.settings().child("files");
  for (const auto& o : cosim::outputs_of(rt.service(), rt.settings())) {
    const std::string path = files.get_string(o.name, "");
    cosim::with_data_type(o.type, [&](auto tag) {
      using T = decltype(tag);
      auto& out = rt.output<T>(o.name);
      auto rows = std::make_shared<const std::vector<std::vector<double>>>(
          read_rows(path, cosim::RecordFields<T>::names()));
      if (static_cast<cosim::StepIndex>(rows->size()) < rt.config().steps)
        throw std::runtime_error(path + " has rows for " + std::to_string(rows->size()) +
                                 " steps; the run has " + std::to_string(rt.config().steps));
      publishers->push_back([&out, rows](const cosim::StepContext& ctx) {
        out.publish(
            ctx, cosim::RecordFields<T>::from_values(rows->at(static_cast<std::size_t>(ctx.step))));
      });
    });
  }
  rt.declare_memoryless();
  rt.on_outputs([publishers](const cosim::StepContext& ctx) {
    for (const auto& p : *publishers) p(ctx);
  });
}

}  // namespace

namespace cosim::services {

const ServiceEntry& replay_source() {
  static const ServiceEntry entry{
      "replay_source",
      "cosim_replay_source: publishes the rows of recorded CSVs as its outputs (cosim replay)",
      configure};
  return entry;
}

}  // namespace cosim::services
