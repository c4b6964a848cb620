#include "app/option_checks.h"

#include "base/error.h"
#include "motion/path_spec.h"

#include <charconv>
#include <cmath>
#include <optional>

namespace flythrough {

namespace {

std::optional<double> parse_finite(const std::string& text) {
  double value = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || ec != std::errc() || ptr != text.data() + text.size() || !std::isfinite(value))
    return std::nullopt;
  return value;
}

// CLI11 puts "--option: " in front of the text a validator returns.
CLI::Validator number_check(std::string description, std::string rule, double min, double max, bool open_min) {
  return CLI::Validator(
      [rule, min, max, open_min](std::string& text) -> std::string {
        const auto value = parse_finite(text);
        if (!value || (open_min ? *value <= min : *value < min) || *value > max) return rule + ", got " + quoted(text);
        return "";
      },
      std::move(description));
}

}  // namespace

std::string number_text(double x) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, x);
  return std::string(buffer, result.ptr);
}

CLI::Validator positive_number() {
  return number_check("NUMBER > 0", "must be a finite number > 0", 0, HUGE_VAL, true);
}

CLI::Validator fps_number() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const auto value = parse_finite(text);
        if (!value || *value <= 0) return "must be a finite number > 0, got " + quoted(text);
        if (!fps_in_range(*value)) return std::string(kFpsRangeRule) + ", got " + quoted(text);
        return "";
      },
      "NUMBER > 0");
}

CLI::Validator non_negative_number() {
  return number_check("NUMBER >= 0", "must be a finite number >= 0", 0, HUGE_VAL, false);
}

CLI::Validator number_in(double min, double max) {
  const std::string range = number_text(min) + ".." + number_text(max);
  return number_check("NUMBER in " + range, "must be a number in " + range, min, max, false);
}

CLI::Validator integer_in(long long min, long long max) {
  const std::string range = std::to_string(min) + ".." + std::to_string(max);
  return CLI::Validator(
      [range, min, max](std::string& text) -> std::string {
        long long value = 0;
        const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
        if (text.empty() || ec != std::errc() || ptr != text.data() + text.size() || value < min || value > max)
          return "must be an integer in " + range + ", got " + quoted(text);
        return "";
      },
      "INTEGER in " + range);
}

CLI::Validator non_empty(std::string leave_out_means) {
  return CLI::Validator(
      [leave_out_means](std::string& text) -> std::string {
        return text.empty() ? "must not be empty (" + leave_out_means + ")" : "";
      },
      "TEXT");
}

}  // namespace flythrough
