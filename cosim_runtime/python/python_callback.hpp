#pragma once
// A Python callable held by the C++ runtime, whose step handlers run on DDS listener threads:
// the GIL is taken to call it and to let it go, and a Python exception becomes a C++ one with
// the Python message (the runtime turns that into a failed step naming it).
#include <pybind11/pybind11.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

namespace cosim::python {

namespace py = pybind11;

// "ValueError: bad value (at /path/script.py(12): outputs)" from pybind11's
// "ValueError: bad value\n\nAt:\n  /path/script.py(12): outputs\n  ..." (innermost frame first).
std::string one_line(const py::error_already_set& e);

class PyCallback {
 public:
  PyCallback() = default;
  explicit PyCallback(py::object f)
      : f_(new py::object(std::move(f)), [](py::object* o) {
          py::gil_scoped_acquire gil;
          delete o;
        }) {}
  explicit operator bool() const { return f_ && !f_->is_none(); }

  // Calls it with the GIL; the result is converted by `convert` while the GIL is still held.
  template <class Convert, class... Args>
  auto call(Convert&& convert, Args&&... args) const {
    py::gil_scoped_acquire gil;
    try {
      return convert((*f_)(std::forward<Args>(args)...));
    } catch (py::error_already_set& e) {
      std::fprintf(stderr, "%s\n", e.what());  // the whole traceback, in the participant's log
      throw std::runtime_error(one_line(e));
    }
  }
  template <class... Args>
  void operator()(Args&&... args) const {
    call([](const py::object&) {}, std::forward<Args>(args)...);
  }

 private:
  std::shared_ptr<py::object> f_;
};

}  // namespace cosim::python
