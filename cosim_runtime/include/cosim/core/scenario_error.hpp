#pragma once
#include <stdexcept>
#include <string>

namespace cosim {

// Where something is in a scenario: "file:line:column" (1-based), or "--set KEY" for a value
// that came from the command line.
struct SourceLocation {
  std::string origin;
  int line = 0;    // 0 = unknown
  int column = 0;  // 0 = unknown
  std::string str() const;
};

// A scenario that cannot be used. what() is one line: "LOCATION: message".
class ScenarioError : public std::runtime_error {
 public:
  ScenarioError(const SourceLocation& where, const std::string& message);
  const SourceLocation& where() const { return where_; }
  const std::string& message() const { return message_; }

 private:
  SourceLocation where_;
  std::string message_;
};

}  // namespace cosim
