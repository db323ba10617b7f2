#include "python_callback.hpp"

namespace cosim::python {

std::string one_line(const py::error_already_set& e) {
  const std::string what = e.what();
  std::string line = what.substr(0, what.find('\n'));
  const std::size_t at = what.find("\nAt:\n");
  if (at != std::string::npos) {
    std::string frame = what.substr(at + 5);
    frame = frame.substr(0, frame.find('\n'));
    frame.erase(0, frame.find_first_not_of(' '));
    if (!frame.empty()) line += " (at " + frame + ")";
  }
  return line;
}

}  // namespace cosim::python
