#include "motion/arc_length_spec.h"

#include "motion/quadrature.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <system_error>

namespace flythrough {

namespace {

constexpr std::array<std::string_view, 2> kChordTableKeys{"samples", "lookup"};
constexpr std::array<std::string_view, 1> kAdaptiveChordKeys{"tolerance"};
constexpr std::array<std::string_view, 3> kGaussKeys{"order", "pieces", "inverse"};
constexpr std::array<std::string_view, 3> kAdaptiveGaussKeys{"tolerance", "order", "inverse"};

constexpr std::array<ArcLengthMethod, 4> kMethods{ArcLengthMethod::ChordTable, ArcLengthMethod::AdaptiveChord,
                                                  ArcLengthMethod::Gauss, ArcLengthMethod::AdaptiveGauss};
constexpr std::array<RootFinder, 4> kFinders{RootFinder::Bisection, RootFinder::Newton, RootFinder::Secant,
                                             RootFinder::NewtonBisection};

// Shortest text that reads back as the same double ("1e-6", "200", "0.25"); whole numbers in full.
std::string number_text(double x) {
  if (std::floor(x) == x && std::abs(x) < 1e15) return std::to_string(static_cast<long long>(x));
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, x);
  std::string text(buffer, ec == std::errc() ? end : buffer);
  const size_t e = text.find('e');
  if (e == std::string::npos) return text;
  // to_chars writes "1e-06"; the exponent's sign "+" and leading zeros add nothing.
  std::string mantissa = text.substr(0, e), exponent = text.substr(e + 1);
  std::string sign;
  if (!exponent.empty() && (exponent[0] == '-' || exponent[0] == '+')) {
    if (exponent[0] == '-') sign = "-";
    exponent.erase(0, 1);
  }
  while (exponent.size() > 1 && exponent[0] == '0') exponent.erase(0, 1);
  return mantissa + "e" + sign + exponent;
}

// The user's text in quotes for a message. Text with a control byte is not echoed, so a message
// stays one line; base's quoted() escapes instead, but these messages keep the text they always had.
std::string quoted_text(std::string_view text) {
  const auto control = [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; };
  if (std::any_of(text.begin(), text.end(), control)) return "a text with a control character";
  std::string out;  // appended, not "\"" + text + "\"", which GCC 12 wrongly flags (-Wrestrict)
  out.reserve(text.size() + 2);
  out += '"';
  out += text;
  out += '"';
  return out;
}

template <class T, size_t N>
std::string names_of(const std::array<T, N>& values) {
  std::string list;
  for (const T& value : values) list += (list.empty() ? "" : ", ") + to_string(value);
  return list;
}

std::string got(const ArcLengthValue& value) {
  if (const double* x = std::get_if<double>(&value)) return "got " + number_text(*x);
  return "got " + quoted_text(std::get<std::string>(value));
}

// The failure of `key`: WHERE is the key, so a reader can prefix its own location.
tl::unexpected<Error> key_error(std::string_view key, std::string what) {
  return fail("", std::string(key), std::move(what));
}

// A whole number in [lo, hi], or the reason it is not one.
Result<int> whole_number(std::string_view key, const ArcLengthValue& value, int lo, int hi) {
  const double* x = std::get_if<double>(&value);
  if (!x || !(*x >= lo && *x <= hi) || std::floor(*x) != *x)
    return key_error(
        key, "must be a whole number from " + std::to_string(lo) + " to " + std::to_string(hi) + ", " + got(value));
  return static_cast<int>(*x);
}

Result<double> tolerance(std::string_view key, const ArcLengthValue& value, double lo, double hi) {
  const double* x = std::get_if<double>(&value);
  if (!x || !std::isfinite(*x) || !(*x >= lo && *x <= hi))
    return key_error(key, "must be a number from " + number_text(lo) + " to " + number_text(hi) + ", " + got(value));
  return *x;
}

template <class E, size_t N>
Result<E> name(std::string_view key, const ArcLengthValue& value, std::optional<E> (*lookup)(std::string_view),
               const std::array<E, N>& all) {
  const std::string* text = std::get_if<std::string>(&value);
  const std::optional<E> found = text ? lookup(*text) : std::nullopt;
  if (!found)
    return key_error(key, (text ? "unknown value " + quoted_text(*text) : "expected a name, " + got(value)) +
                              " (allowed: " + names_of(all) + ")");
  return *found;
}

bool takes_key(ArcLengthMethod method, std::string_view key) {
  for (const std::string_view k : arc_length_keys(method))
    if (k == key) return true;
  return false;
}

std::string key_list(ArcLengthMethod method) {
  std::string list;
  for (const std::string_view k : arc_length_keys(method)) list += (list.empty() ? "" : ", ") + std::string(k);
  return list;
}

}  // namespace

std::span<const std::string_view> arc_length_keys(ArcLengthMethod method) {
  switch (method) {
    case ArcLengthMethod::ChordTable: return kChordTableKeys;
    case ArcLengthMethod::AdaptiveChord: return kAdaptiveChordKeys;
    case ArcLengthMethod::Gauss: return kGaussKeys;
    case ArcLengthMethod::AdaptiveGauss: return kAdaptiveGaussKeys;
  }
  return {};
}

std::optional<ArcLengthMethod> arc_length_method_named(std::string_view name) {
  for (const ArcLengthMethod m : kMethods)
    if (to_string(m) == name) return m;
  return std::nullopt;
}

std::optional<TableLookup> table_lookup_named(std::string_view name) {
  if (name == "round") return TableLookup::Round;
  if (name == "linear") return TableLookup::Linear;
  return std::nullopt;
}

std::optional<RootFinder> root_finder_named(std::string_view name) {
  for (const RootFinder f : kFinders)
    if (to_string(f) == name) return f;
  return std::nullopt;
}

std::string to_string(TableLookup lookup) { return lookup == TableLookup::Round ? "round" : "linear"; }

Result<ArcLengthSettings> with_arc_length_field(ArcLengthSettings s, std::string_view key,
                                                const ArcLengthValue& value) {
  if (!takes_key(s.method, key)) {
    std::string why =
        "unknown key " + quoted_text(key) + " for " + to_string(s.method) + " (allowed: " + key_list(s.method) + ")";
    if (key == "inverse") why += "; chord tables interpolate both ways, no root finder";
    return key_error(key, why);
  }
  // The checked value into its field of s; s, or the failure.
  const auto set = [&s](auto& field, auto checked) -> Result<ArcLengthSettings> {
    if (!checked) return fail(checked.error());
    field = *checked;
    return s;
  };
  const bool adaptive = s.method == ArcLengthMethod::AdaptiveGauss;
  if (key == "samples") return set(s.chord_samples, whole_number(key, value, 1, kMaxChordSamples));
  if (key == "lookup") {
    constexpr std::array<TableLookup, 2> kLookups{TableLookup::Round, TableLookup::Linear};
    return set(s.lookup, name(key, value, &table_lookup_named, kLookups));
  }
  if (key == "tolerance")
    return adaptive ? set(s.tolerance, tolerance(key, value, kMinGaussTolerance, kMaxGaussTolerance))
                    : set(s.chord_tolerance, tolerance(key, value, kMinChordTolerance, kMaxChordTolerance));
  if (key == "order")
    return set(s.gauss_order, whole_number(key, value, adaptive ? kMinAdaptiveGaussOrder : 1, kMaxGaussOrder));
  if (key == "pieces") return set(s.gauss_intervals, whole_number(key, value, 1, kMaxGaussPieces));
  return set(s.root_finder, name(key, value, &root_finder_named, kFinders));  // "inverse", the last key
}

namespace {

// A text value: a number where it reads fully as one, else a name; the setter checks which it wants.
ArcLengthValue text_value(std::string_view text) {
  double x = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), x);
  if (ec == std::errc() && end == text.data() + text.size() && !text.empty()) return x;
  return std::string(text);
}

std::vector<std::string_view> split(std::string_view text, char separator) {
  std::vector<std::string_view> parts;
  for (size_t start = 0;;) {
    const size_t end = text.find(separator, start);
    parts.push_back(text.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start));
    if (end == std::string_view::npos) return parts;
    start = end + 1;
  }
}

// "chord-table:SAMPLES:LOOKUP": the positional form of a method, for messages.
std::string shape(ArcLengthMethod method) {
  std::string text = to_string(method);
  for (const std::string_view key : arc_length_keys(method)) {
    if (key == "inverse") continue;
    text += ':';
    for (const char c : key) text += char(c - 'a' + 'A');
  }
  return text;
}

}  // namespace

Result<ArcLengthSettings> arc_length_from_fields(std::span<const ArcLengthField> fields) {
  const auto method = std::find_if(fields.begin(), fields.end(), [](const auto& f) { return f.key == "method"; });
  if (method == fields.end()) return key_error("method", "missing required key (allowed: " + names_of(kMethods) + ")");
  const Result<ArcLengthMethod> named = name("method", method->value, &arc_length_method_named, kMethods);
  if (!named) return fail(named.error());
  Result<ArcLengthSettings> s = ArcLengthSettings{};
  s->method = *named;
  std::vector<std::string_view> seen;
  for (const ArcLengthField& field : fields) {
    if (std::find(seen.begin(), seen.end(), field.key) != seen.end()) return key_error(field.key, "given twice");
    seen.push_back(field.key);
    if (field.key == "method") continue;
    s = with_arc_length_field(std::move(*s), field.key, field.value);
    if (!s) return s;
  }
  return s;
}

Result<ArcLengthSettings> parse_arc_length_spec(std::string_view text) {
  const std::vector<std::string_view> options = split(text, ',');
  const std::vector<std::string_view> positional = split(options[0], ':');
  std::vector<ArcLengthField> fields{{"method", std::string(positional[0])}};
  if (const std::optional<ArcLengthMethod> method = arc_length_method_named(positional[0])) {
    const auto keys = arc_length_keys(*method);
    const size_t slots = keys.size() - (keys.back() == "inverse" ? 1 : 0);
    if (positional.size() - 1 > slots)
      return key_error("", "too many values in " + quoted_text(options[0]) + " (the form is " + shape(*method) + ")");
    for (size_t i = 1; i < positional.size(); ++i) fields.push_back({keys[i - 1], text_value(positional[i])});
  }
  for (const std::string_view option : std::span(options).subspan(1)) {
    const size_t eq = option.find('=');
    if (eq == std::string_view::npos) return key_error("", "expected KEY=VALUE after ',', got " + quoted_text(option));
    fields.push_back({option.substr(0, eq), text_value(option.substr(eq + 1))});
  }
  return arc_length_from_fields(fields);  // an unknown method fails there, before any value
}

std::vector<ArcLengthField> arc_length_fields(const ArcLengthSettings& s) {
  std::vector<ArcLengthField> fields{{"method", to_string(s.method)}};
  for (const std::string_view key : arc_length_keys(s.method)) {
    const bool adaptive = s.method == ArcLengthMethod::AdaptiveGauss;
    if (key == "samples") fields.push_back({key, double(s.chord_samples)});
    if (key == "lookup") fields.push_back({key, to_string(s.lookup)});
    if (key == "tolerance") fields.push_back({key, adaptive ? s.tolerance : s.chord_tolerance});
    if (key == "order") fields.push_back({key, double(s.gauss_order)});
    if (key == "pieces") fields.push_back({key, double(s.gauss_intervals)});
    if (key == "inverse" && s.root_finder != RootFinder::NewtonBisection)
      fields.push_back({key, to_string(s.root_finder)});
  }
  return fields;
}

std::string describe(const ArcLengthSettings& settings) {
  std::string text;
  for (const ArcLengthField& field : arc_length_fields(settings)) {
    const double* x = std::get_if<double>(&field.value);
    const std::string value = x ? number_text(*x) : std::get<std::string>(field.value);
    if (field.key == "method") text = value;
    else if (field.key == "inverse") text += ",inverse=" + value;
    else text += ":" + value;
  }
  return text;
}

bool is_default(const ArcLengthSettings& s) {
  const ArcLengthSettings d;
  return s.method == d.method && s.tolerance == d.tolerance && s.gauss_order == d.gauss_order &&
         s.max_depth == d.max_depth && s.root_finder == d.root_finder && s.inverse_tolerance == d.inverse_tolerance &&
         s.max_iterations == d.max_iterations;
}

}  // namespace flythrough
