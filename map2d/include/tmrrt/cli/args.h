// The command-line parser every tool of the suite uses: options are declared with their bounds and
// help text, parsed once, and any bad argument is a UsageError that names the flag.
//
//   cli::ArgParser args("sim_run", "one episode with the nearest-frontier picker");
//   args.count("--robots", robots, 1, 100, "robots");
//   if (const auto code = args.parseCommandLine(argc, argv)) return *code;
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace tmrrt::cli {

/// \brief A refused command line; what() names the flag and what is wrong with its value.
class UsageError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// A finite number in [lo, hi]; `what` names it in the error ("--time-limit").
double parseReal(const std::string& what, const std::string& text, double lo, double hi);
/// A whole number (decimal digits only) in [lo, hi].
std::uint64_t parseWhole(const std::string& what, const std::string& text, std::uint64_t lo,
                         std::uint64_t hi);

/// \brief One tool's options. Declare each option with the variable it fills, then parse.
class ArgParser {
 public:
  ArgParser(std::string tool, std::string synopsis);

  /// --name: sets `target` to true.
  void flag(const std::string& name, bool& target, const std::string& help);
  /// --name VALUE: any non-empty text.
  void text(const std::string& name, std::string& target, const std::string& value_name,
            const std::string& help);
  /// --name VALUE: one of `options`.
  void choice(const std::string& name, std::string& target, const std::vector<std::string>& options,
              const std::string& help);
  /// --name X: a finite number in [lo, hi].
  void real(const std::string& name, double& target, double lo, double hi, const std::string& help);
  /// --name N: a whole number in [lo, hi].
  void count(const std::string& name, std::size_t& target, std::size_t lo, std::size_t hi,
             const std::string& help);
  void whole(const std::string& name, std::uint64_t& target, std::uint64_t lo, std::uint64_t hi,
             const std::string& help);
  void integer(const std::string& name, int& target, int lo, int hi, const std::string& help);
  /// --name VALUE, repeatable: every value is appended.
  void list(const std::string& name, std::vector<std::string>& target,
            const std::string& value_name, const std::string& help);
  /// Arguments that are not options (after the options, or anywhere); refused when not declared.
  void positionals(std::vector<std::string>& target, const std::string& value_name,
                   const std::string& help);
  /// The option must be given.
  void require(const std::string& name);

  /// Parse argv[1..argc-1]. Returns false (and parses nothing more) when --help or -h is given.
  /// Throws UsageError naming the flag on an unknown option, a missing or bad value, an option
  /// given twice (except lists) or a required option missing.
  bool parse(int argc, const char* const* argv);
  /// parse() for main(): prints the usage on --help (stdout, exit code 0) or the error and the
  /// usage on a bad command line (stderr, exit code 2) and returns that exit code; nullopt when
  /// the tool should go on.
  std::optional<int> parseCommandLine(int argc, const char* const* argv);

  /// Was the option on the command line?
  bool given(const std::string& name) const;
  std::string usage() const;
  const std::string& tool() const { return tool_; }

 private:
  struct Option {
    std::string name, value_name, help;
    std::function<void(const std::string&)> set;  ///< empty for flags
    bool repeatable{false}, required{false}, seen{false};
    bool* flag{nullptr};
  };
  Option& add(const std::string& name, const std::string& value_name, const std::string& help);
  Option* find(const std::string& name);
  const Option* find(const std::string& name) const;

  std::string tool_, synopsis_;
  std::vector<Option> options_;
  std::vector<std::string>* positionals_{nullptr};
  std::string positional_name_, positional_help_;
};

}  // namespace tmrrt::cli
