#include "motion/method_comparison_format.h"

#include "motion/arc_length_spec.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <string_view>

namespace flythrough {

namespace {

std::string printed(const char* format, double x) {
  char text[48];
  std::snprintf(text, sizeof text, format, x);
  return text;
}

// Errors to two significant digits, as the bench prints them; exact zeros as "0".
std::string error_text(double x) { return x == 0 ? "0" : printed("%.1e", x); }

std::string percent_text(std::optional<double> fraction) {
  if (!fraction) return "-";
  const double p = 100 * *fraction;
  return p == 0 ? "0" : printed(p >= 0.1 ? "%.3g" : "%.1e", p);
}

std::string time_text(double x) { return x == 0 ? "-" : printed(x >= 100 ? "%.0f" : "%.3g", x); }

// ---- a tiny JSON writer: no library in src/motion ----

std::string json_number(double x) {
  if (!std::isfinite(x)) return "null";
  if (std::floor(x) == x && std::abs(x) < 1e15) return std::to_string(static_cast<long long>(x));
  char text[32];
  const auto [end, ec] = std::to_chars(text, text + sizeof text, x);
  return ec == std::errc() ? std::string(text, end) : "null";
}

std::string json_string(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') out += std::string("\\") + c;
    else if (byte < 0x20) out += printed("\\u%04x", byte);
    else out += c;
  }
  return out + "\"";
}

std::string json_fields(const ArcLengthSettings& settings) {
  std::string out = "{";
  for (const ArcLengthField& field : arc_length_fields(settings)) {
    if (out.size() > 1) out += ", ";
    const double* x = std::get_if<double>(&field.value);
    out += json_string(field.key) + ": " + (x ? json_number(*x) : json_string(std::get<std::string>(field.value)));
  }
  return out + "}";
}

std::string json_row(const MethodRow& row) {
  return "{\"spec\": " + json_string(row.spec) + ", \"arc_length\": " + json_fields(row.settings) +
         ", \"default\": " + (row.is_default ? "true" : "false") + ", \"entries\": " + std::to_string(row.entries) +
         ", \"length_error\": " + json_number(row.length_error) +
         ", \"max_inverse_error\": " + json_number(row.inverse_error) +
         ", \"max_frame_speed_error\": " + (row.frame_speed_error ? json_number(*row.frame_speed_error) : "null") +
         ", \"build_ms\": " + json_number(row.build_ms) + ", \"lookup_ns\": " + json_number(row.lookup_ns) + "}";
}

std::string json_reference(const ReferenceSummary& r) {
  const std::string check = r.check_order == 0 ? "null"
                                               : "{\"order\": " + std::to_string(r.check_order) +
                                                     ", \"pieces\": " + std::to_string(r.check_pieces) +
                                                     ", \"length_difference\": " + json_number(r.check_length) +
                                                     ", \"max_s_difference\": " + json_number(r.check_s) + "}";
  return "{\"segments\": " + std::to_string(r.segments) + ", \"order\": " + std::to_string(r.order) +
         ", \"pieces\": " + std::to_string(r.pieces) + ", \"length\": " + json_number(r.length) +
         ", \"check\": " + check + "}";
}

}  // namespace

std::string comparison_text(const MethodComparison& c) {
  const ReferenceSummary& r = c.reference;
  std::string out = "Reference: composite Gauss-Legendre, " + std::to_string(r.order) + " points on " +
                    std::to_string(r.pieces) + " equal pieces per segment (" + std::to_string(r.segments) +
                    (r.segments == 1 ? " segment" : " segments") + "), L_ref = " + printed("%.10g", r.length);
  if (r.check_order != 0)
    out += "; against " + std::to_string(r.check_order) + " points on " + std::to_string(r.check_pieces) +
           " pieces: length " + error_text(r.check_length) + ", max |s_ref - s_check| " + error_text(r.check_s) + " L";
  out += ".\n";
  if (c.frames > 0)
    out += "Frames: " + std::to_string(c.frames) + " at " + printed("%g", c.fps) + " fps over " +
           printed("%g", c.duration) + " s; speed error per frame relative to the mean frame step.\n\n";
  else out += "Frames: knot-times timing, the camera does not go through u(s): no speed error.\n\n";
  out +=
      "| method | entries | length err | max \\|s(u(s)) - s\\| / L | max frame speed err % | build ms | "
      "param_at ns |\n|---|---:|---:|---:|---:|---:|---:|\n";
  for (const MethodRow& row : c.rows)
    out += "| " + row.spec + (row.is_default ? " **(default)**" : "") + " | " + std::to_string(row.entries) + " | " +
           error_text(row.length_error) + " | " + error_text(row.inverse_error) + " | " +
           percent_text(row.frame_speed_error) + " | " + time_text(row.build_ms) + " | " + time_text(row.lookup_ns) +
           " |\n";
  return out;
}

std::string comparison_json(const MethodComparison& c) {
  std::string out = "{\"reference\": " + json_reference(c.reference) +
                    ",\n \"frames\": {\"count\": " + std::to_string(c.frames) + ", \"fps\": " + json_number(c.fps) +
                    ", \"duration\": " + json_number(c.duration) + "},\n \"methods\": [";
  for (size_t i = 0; i < c.rows.size(); ++i) out += (i ? ",\n  " : "\n  ") + json_row(c.rows[i]);
  return out + "\n]}\n";
}

}  // namespace flythrough
