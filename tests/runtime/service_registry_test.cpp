// `cosim` links every service of the framework's own catalog (the registry cosim run --inproc
// starts them from), under the catalog's name. Not linked, and always a process of their own: a
// service brought in by its own service file (cosim/core/service_file.hpp), and `python` (a
// script over the cosim module; cosim run --inproc refuses it).
#include "cosim/service_registry/service_registry.hpp"

#include <gtest/gtest.h>

#include <set>

#include "cosim/core/service_catalog.hpp"
#include "cosim/core/service_file.hpp"

namespace cosim {
namespace {

TEST(ServiceRegistry, EveryCatalogServiceIsLinkedOnceUnderItsName) {
  std::set<std::string> processes_only = {"python"};
  for (const auto& f : load_service_files()) processes_only.insert(f.spec.name);
  std::size_t linked = 0;
  for (const auto& s : service_catalog()) {
    const ServiceEntry* e = find_linked_service(s.name);
    if (processes_only.count(s.name)) {
      EXPECT_EQ(e, nullptr) << s.name << " is linked";
      continue;
    }
    ++linked;
    ASSERT_NE(e, nullptr) << s.name << " is in the catalog but not linked";
    EXPECT_EQ(e->name, s.name);
    EXPECT_FALSE(e->about.empty()) << s.name;
    EXPECT_TRUE(static_cast<bool>(e->configure)) << s.name;
  }
  EXPECT_EQ(linked_services().size(), linked);
  EXPECT_EQ(find_linked_service("warp_drive"), nullptr);
}

TEST(ServiceRegistry, TheWorkedExamplesComeFromTheirServiceFiles) {
  std::set<std::string> from_files;
  for (const auto& f : load_service_files()) from_files.insert(f.spec.name);
  EXPECT_TRUE(from_files.count("cmg_pd"));
  EXPECT_TRUE(from_files.count("cmg_linear_plant"));
}

}  // namespace
}  // namespace cosim
