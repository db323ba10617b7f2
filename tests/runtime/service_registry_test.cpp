// `cosim` links every service of the catalog (the registry cosim run --inproc starts them from),
// under the catalog's name. The one exception is `python`: a script over the cosim module, always
// a process of its own (cosim run --inproc refuses it).
#include "cosim/service_registry/service_registry.hpp"

#include <gtest/gtest.h>

#include "cosim/core/service_catalog.hpp"

namespace cosim {
namespace {

TEST(ServiceRegistry, EveryCatalogServiceIsLinkedOnceUnderItsName) {
  std::size_t linked = 0;
  for (const auto& s : service_catalog()) {
    if (s.name == "python") {
      EXPECT_EQ(find_linked_service(s.name), nullptr);
      continue;
    }
    ++linked;
    const ServiceEntry* e = find_linked_service(s.name);
    ASSERT_NE(e, nullptr) << s.name << " is in the catalog but not linked";
    EXPECT_EQ(e->name, s.name);
    EXPECT_FALSE(e->about.empty()) << s.name;
    EXPECT_TRUE(static_cast<bool>(e->configure)) << s.name;
  }
  EXPECT_EQ(linked_services().size(), linked);
  EXPECT_EQ(find_linked_service("warp_drive"), nullptr);
}

}  // namespace
}  // namespace cosim
