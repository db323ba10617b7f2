#pragma once
// A user callback must never throw into a vendor thread: report it and drop the sample.
#include <cstdio>
#include <exception>
#include <string>

namespace cosim::detail {

template <class F>
void invoke_logged(const char* vendor, const std::string& topic, F&& f) noexcept {
  try {
    f();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cosim transport (%s): callback on topic '%s' threw: %s\n", vendor,
                 topic.c_str(), e.what());
  } catch (...) {
    std::fprintf(stderr, "cosim transport (%s): callback on topic '%s' threw a non-exception\n",
                 vendor, topic.c_str());
  }
}

}  // namespace cosim::detail
