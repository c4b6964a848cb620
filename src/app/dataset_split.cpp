#include "app/dataset_split.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

namespace flythrough {

namespace {

Status add_fraction(SplitSpec& spec, const std::string& item, std::array<bool, 3>& seen) {
  const std::size_t eq = item.find('=');
  const std::string name = item.substr(0, eq);
  int index = -1;
  for (int i = 0; i < 3; ++i)
    if (name == kSplitNames[i]) index = i;
  if (eq == std::string::npos || index < 0)
    return fail("", "--split", quoted(item) + " is not NAME=FRACTION with NAME train, val or test");
  if (seen[index]) return fail("", "--split", name + " is given twice");
  seen[index] = true;
  const std::string number = item.substr(eq + 1);
  char* end = nullptr;
  const double f = std::strtod(number.c_str(), &end);
  if (number.empty() || *end != '\0' || !std::isfinite(f) || f < 0 || f > 1)
    return fail("", "--split", name + " fraction " + quoted(number) + " is not a number in [0, 1]");
  spec.fractions[index] = f;
  return {};
}

}  // namespace

Result<SplitSpec> parse_split(const std::string& text) {
  SplitSpec spec;
  std::array<bool, 3> seen{false, false, false};
  std::stringstream list(text);
  for (std::string item; std::getline(list, item, ',');)
    if (Status added = add_fraction(spec, item, seen); !added) return fail(added.error());
  if (text.empty() || text.back() == ',') return fail("", "--split", "empty item in " + quoted(text));
  const double sum = spec.fractions[0] + spec.fractions[1] + spec.fractions[2];
  if (std::abs(sum - 1) > 1e-9) return fail("", "--split", "the fractions sum to " + std::to_string(sum) + ", not 1");
  return spec;
}

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

SplitName split_of(int frame, const SplitSpec& split, std::uint32_t seed) {
  const std::uint64_t key = (std::uint64_t(seed) << 32) + std::uint64_t(std::uint32_t(frame));
  const double u = double(splitmix64(key) >> 11) * 0x1.0p-53;  // 53 random bits: exact in a double, < 1
  if (u < split.fractions[0]) return SplitName::Train;
  if (u < split.fractions[0] + split.fractions[1]) return SplitName::Val;
  return SplitName::Test;
}

std::vector<int> frames_of_split(const std::vector<int>& frames, const SplitSpec& split, std::uint32_t seed,
                                 SplitName name) {
  std::vector<int> kept;
  for (const int k : frames)
    if (split_of(k, split, seed) == name) kept.push_back(k);
  return kept;
}

}  // namespace flythrough
