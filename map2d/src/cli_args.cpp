#include "tmrrt/cli/args.h"

#include <charconv>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace tmrrt::cli {
namespace {

/// Shortest text of a bound: 1800, not 1800.000000.
std::string bound(double v) {
  std::ostringstream s;
  s.imbue(std::locale::classic());
  s << std::setprecision(15) << v;
  return s.str();
}

std::string quoted(const std::string& text) {
  return "'" + text + "'";
}

std::string joined(const std::vector<std::string>& options) {
  std::string out;
  for (const std::string& o : options) out += (out.empty() ? "" : " | ") + o;
  return out;
}

}  // namespace

double parseReal(const std::string& what, const std::string& text, double lo, double hi) {
  double v = 0.;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (text.empty() || ec == std::errc::invalid_argument || ptr != end)
    throw UsageError(what + ": " + quoted(text) + " is not a number");
  if (ec == std::errc::result_out_of_range || !std::isfinite(v))
    throw UsageError(what + ": " + quoted(text) + " is not a finite number");
  if (!(v >= lo && v <= hi))
    throw UsageError(what + ": " + text + " is outside [" + bound(lo) + ", " + bound(hi) + "]");
  return v;
}

std::uint64_t parseWhole(const std::string& what, const std::string& text, std::uint64_t lo,
                         std::uint64_t hi) {
  std::uint64_t v = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  const bool digits = !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
  if (!digits || ec == std::errc::invalid_argument || ptr != end)
    throw UsageError(what + ": " + quoted(text) + " is not a whole number >= 0");
  if (ec == std::errc::result_out_of_range || v < lo || v > hi)
    throw UsageError(what + ": " + text + " is outside [" + std::to_string(lo) + ", " +
                     std::to_string(hi) + "]");
  return v;
}

ArgParser::ArgParser(std::string tool, std::string synopsis)
    : tool_(std::move(tool)), synopsis_(std::move(synopsis)) {}

ArgParser::Option& ArgParser::add(const std::string& name, const std::string& value_name,
                                  const std::string& help) {
  if (name.rfind("--", 0) != 0 || find(name))
    throw std::logic_error("ArgParser: bad or repeated option name " + name);
  options_.push_back({name, value_name, help, nullptr, false, false, false, nullptr});
  return options_.back();
}

ArgParser::Option* ArgParser::find(const std::string& name) {
  for (Option& o : options_)
    if (o.name == name) return &o;
  return nullptr;
}

const ArgParser::Option* ArgParser::find(const std::string& name) const {
  for (const Option& o : options_)
    if (o.name == name) return &o;
  return nullptr;
}

void ArgParser::flag(const std::string& name, bool& target, const std::string& help) {
  add(name, "", help).flag = &target;
}

void ArgParser::text(const std::string& name, std::string& target, const std::string& value_name,
                     const std::string& help) {
  add(name, value_name, help).set = [&target](const std::string& v) { target = v; };
}

void ArgParser::choice(const std::string& name, std::string& target,
                       const std::vector<std::string>& options, const std::string& help) {
  add(name, joined(options), help).set = [name, &target, options](const std::string& v) {
    for (const std::string& o : options)
      if (o == v) {
        target = v;
        return;
      }
    throw UsageError(name + ": " + quoted(v) + " is not one of " + joined(options));
  };
}

void ArgParser::real(const std::string& name, double& target, double lo, double hi,
                     const std::string& help) {
  add(name, "X", help).set = [name, &target, lo, hi](const std::string& v) {
    target = parseReal(name, v, lo, hi);
  };
}

void ArgParser::count(const std::string& name, std::size_t& target, std::size_t lo, std::size_t hi,
                      const std::string& help) {
  add(name, "N", help).set = [name, &target, lo, hi](const std::string& v) {
    target = static_cast<std::size_t>(parseWhole(name, v, lo, hi));
  };
}

void ArgParser::whole(const std::string& name, std::uint64_t& target, std::uint64_t lo,
                      std::uint64_t hi, const std::string& help) {
  add(name, "N", help).set = [name, &target, lo, hi](const std::string& v) {
    target = parseWhole(name, v, lo, hi);
  };
}

void ArgParser::integer(const std::string& name, int& target, int lo, int hi,
                        const std::string& help) {
  add(name, "N", help).set = [name, &target, lo, hi](const std::string& v) {
    const double x = parseReal(name, v, lo, hi);
    if (x != std::floor(x)) throw UsageError(name + ": " + quoted(v) + " is not a whole number");
    target = static_cast<int>(x);
  };
}

void ArgParser::list(const std::string& name, std::vector<std::string>& target,
                     const std::string& value_name, const std::string& help) {
  Option& o = add(name, value_name, help);
  o.repeatable = true;
  o.set = [&target](const std::string& v) { target.push_back(v); };
}

void ArgParser::positionals(std::vector<std::string>& target, const std::string& value_name,
                            const std::string& help) {
  positionals_ = &target;
  positional_name_ = value_name;
  positional_help_ = help;
}

void ArgParser::require(const std::string& name) {
  Option* o = find(name);
  if (!o) throw std::logic_error("ArgParser: no option " + name);
  o->required = true;
}

bool ArgParser::parse(int argc, const char* const* argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i] ? argv[i] : "";
    if (a == "--help" || a == "-h") return false;
    Option* o = find(a);
    if (!o) {
      if (a.rfind("-", 0) == 0 && a.size() > 1 && !(a[1] >= '0' && a[1] <= '9'))
        throw UsageError("unknown option " + quoted(a));
      if (!positionals_) throw UsageError("unexpected argument " + quoted(a));
      positionals_->push_back(a);
      continue;
    }
    if (o->seen && !o->repeatable) throw UsageError(a + " is given twice");
    o->seen = true;
    if (o->flag) {
      *o->flag = true;
      continue;
    }
    if (i + 1 >= argc || !argv[i + 1]) throw UsageError(a + " needs a value");
    const std::string value = argv[++i];
    if (value.empty()) throw UsageError(a + " needs a value, got ''");
    if (value.rfind("--", 0) == 0) throw UsageError(a + " needs a value, got the option " + value);
    o->set(value);
  }
  for (const Option& o : options_)
    if (o.required && !o.seen) throw UsageError(o.name + " is required");
  return true;
}

std::optional<int> ArgParser::parseCommandLine(int argc, const char* const* argv) {
  try {
    if (parse(argc, argv)) return std::nullopt;
    std::cout << usage();
    return 0;
  } catch (const UsageError& e) {
    std::cerr << tool_ << ": " << e.what() << "\n" << usage();
    return 2;
  }
}

bool ArgParser::given(const std::string& name) const {
  const Option* o = find(name);
  return o && o->seen;
}

std::string ArgParser::usage() const {
  std::ostringstream s;
  s << "usage: " << tool_ << " [options]" << (positionals_ ? " [" + positional_name_ + " ...]" : "")
    << "\n  " << synopsis_ << "\n";
  auto line = [&s](const std::string& left, const std::string& help) {
    s << "  " << left;
    if (left.size() < 24)
      s << std::string(24 - left.size(), ' ');
    else
      s << "\n  " << std::string(24, ' ');
    s << help << "\n";
  };
  for (const Option& o : options_)
    line(o.name + (o.value_name.empty() ? "" : " " + o.value_name), o.help);
  if (positionals_) line(positional_name_, positional_help_);
  line("--help", "this text");
  return s.str();
}

}  // namespace tmrrt::cli
