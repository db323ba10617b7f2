#pragma once
// What a recorder writes (its `format` setting): the CSV per signal (default), the MCAP file
// RUN_DIR/recording.mcap, or both. Parsed in one place for the recorder, `cosim validate`
// (the catalog's check) and the run directory's file list.
#include <string>

#include "cosim/core/settings.hpp"

namespace cosim {

inline constexpr const char* kMcapRecordingFile = "recording.mcap";

struct RecordingFormats {
  bool csv = true;
  bool mcap = false;
};

// Throws ScenarioError naming the key for anything but csv, mcap or both.
inline RecordingFormats recording_formats(const Settings& settings) {
  const std::string f = settings.get_string("format", "csv");
  if (f == "csv") return {true, false};
  if (f == "mcap") return {false, true};
  if (f == "both") return {true, true};
  settings.fail("format", "must be csv, mcap or both, got '" + f + "'");
}

}  // namespace cosim
