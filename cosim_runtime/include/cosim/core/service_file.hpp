#pragma once
// A service's catalog entry in its own folder: NAME.service.yaml, installed into
// <build>/services/ (cosim_add_service_file in cmake/CosimServices.cmake) or found on
// $COSIM_SERVICE_PATH, read by every process that reads the catalog (service_catalog.hpp). It is
// how a service outside the framework's own list comes in without editing the framework:
//
//   name: cmg_pd
//   executable: cmg_pd                 # in <build>/bin, or an absolute path (default: name)
//   description: a PD law on the platform angles
//   inputs:  {measurement: {type: CmgMeasurement, feedthrough: true, required: true}}
//   outputs: {command: CmgCommand}
//   settings: {kp: {kind: number, help: "proportional gain (1/s^2)"}}
//   has_update: false                  # whether it does work in update(k)
//
// An input given as just its type (`measurement: CmgMeasurement`) is required and direct
// feedthrough: right for a controller; a plant says `feedthrough: false`.
#include <string>
#include <vector>

#include "cosim/core/service_catalog.hpp"

namespace cosim {

// Throws ScenarioError naming FILE:LINE:COL and the key.
ServiceSpec parse_service_file(const std::string& text, const std::string& origin);

// The directories searched, in order: each of $COSIM_SERVICE_PATH (':'-separated), then
// <directory of this executable>/../services.
std::vector<std::string> service_file_dirs();
// Every *.service.yaml of those directories, parsed (sorted by file name within a directory).
struct ServiceFile {
  std::string path;
  ServiceSpec spec;
};
std::vector<ServiceFile> load_service_files();

}  // namespace cosim
