// Fuzz target: the `armbench` command line (app::CliProgram: every subcommand's options and
// validators, the unknown-subcommand check), parsed but never run, and the --controllers list
// parser every argument is also given to. The input is the argument list, one argument per line.
// Oracle: parsing never throws (it returns 0 for --help/--version, 1 for any usage error, or
// nothing: a command ready to run); parse_controller_list throws only UsageError; both print
// nothing but through the streams they are given.
#include <sstream>
#include <string>
#include <vector>

#include "app/cli_program.hpp"
#include "experiment/cli_support.hpp"
#include "fuzz_support.hpp"

namespace {
constexpr std::size_t kMaxArguments = 64;

std::vector<std::string> arguments(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> args{"armbench"};
  std::string current;
  for (std::size_t i = 0; i < size && args.size() < kMaxArguments; ++i) {
    const char ch = static_cast<char>(data[i]);
    if (ch == '\n') {
      args.push_back(current);
      current.clear();
    } else {
      current.push_back(ch);
    }
  }
  if (!current.empty() && args.size() < kMaxArguments) args.push_back(current);
  return args;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace armbench;
  const std::vector<std::string> args = arguments(data, size);
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  std::ostringstream out, err;
  try {
    app::CliProgram cli;
    const std::optional<int> code = cli.parse(static_cast<int>(argv.size()), argv.data(), out, err);
    if (code && *code != 0 && *code != 1) fuzz::finding("a parse that ends with neither 0 nor 1");
    if (code && *code == 1 && err.str().empty()) fuzz::finding("a usage error without a message");
  } catch (const std::exception& e) {
    fuzz::finding(std::string("an exception out of CliProgram::parse: ") + e.what());
  }
  for (const std::string& a : args) {
    try {
      (void)experiment::parse_controller_list(a);
    } catch (const experiment::UsageError&) {
    } catch (const std::exception& e) {
      fuzz::finding(std::string("parse_controller_list threw what is not a UsageError: ") + e.what());
    }
  }
  return 0;
}
