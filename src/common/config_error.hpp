#pragma once
// The error every loader of a user-supplied file throws: it names the file, the line (when known),
// the field and the offending value, so the message alone tells a user what to fix.
#include <stdexcept>
#include <string>

namespace armbench {

class ConfigError : public std::runtime_error {
 public:
  ConfigError(std::string file, int line, std::string field, std::string value, std::string problem)
      : std::runtime_error(format(file, line, field, value, problem)),
        file_(std::move(file)),
        line_(line),
        field_(std::move(field)),
        value_(std::move(value)),
        problem_(std::move(problem)) {}

  const std::string& file() const noexcept { return file_; }
  int line() const noexcept { return line_; }  ///< 1-based; 0 when unknown
  const std::string& field() const noexcept { return field_; }
  const std::string& value() const noexcept { return value_; }
  const std::string& problem() const noexcept { return problem_; }  ///< the message without file, field, value

 private:
  static std::string format(const std::string& file, int line, const std::string& field, const std::string& value,
                            const std::string& problem) {
    std::string s = file;
    if (line > 0) s.append(":").append(std::to_string(line));
    s.append(": ");
    if (!field.empty()) s.append("field '").append(field).append("'");
    // A value is quoted at most 80 characters long (a 309-digit number or a huge key says enough).
    if (!value.empty()) s.append(" = '").append(value.size() > 80 ? value.substr(0, 77) + "..." : value).append("'");
    if (!field.empty() || !value.empty()) s.append(": ");
    s.append(problem);
    return s;
  }
  std::string file_;
  int line_;
  std::string field_;
  std::string value_;
  std::string problem_;
};

}  // namespace armbench
