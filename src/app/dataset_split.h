// `render --split train=0.8,val=0.1,test=0.1 [--split-seed S]`: a seeded, stated assignment of the
// job's frames to subsets, written as transforms_train.json / _val / _test beside cameras.json in the
// NeRF-synthetic ("blender") layout that NeRF's loader and nerfstudio's `blender-data` parser read:
// top-level camera_angle_x, frames [{file_path without extension ("./frame_00042": those loaders
// append ".png"), time, transform_matrix}].
//
// The rule: frame k gets u = (splitmix64(S * 2^32 + k) >> 11) / 2^53 in [0, 1) (splitmix64: Steele, Lea
// and Flood 2014, the finalizer of java.util.SplittableRandom) and goes to train when u < f_train,
// else to val when u < f_train + f_val, else to test. It depends only on k and S, so every chunk of
// a farm job, and any later run, assigns every frame the same way.
//
//   auto split = flythrough::parse_split("train=0.8,val=0.1,test=0.1");   // error: where "--split"
//   flythrough::SplitName s = flythrough::split_of(42, *split, 0);
#pragma once

#include "base/error.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace flythrough {

enum class SplitName { Train = 0, Val = 1, Test = 2 };
inline constexpr std::array<const char*, 3> kSplitNames{"train", "val", "test"};

struct SplitSpec {
  std::array<double, 3> fractions{0, 0, 0};  // train, val, test: each in [0, 1], summing to 1
};

// "train=0.8,val=0.1,test=0.1" (any order; a name left out gets 0). Names other than train, val and
// test, repeats, fractions outside [0, 1] or not numbers, or a sum other than 1 (within 1e-9) fail.
Result<SplitSpec> parse_split(const std::string& text);

std::uint64_t splitmix64(std::uint64_t x);

SplitName split_of(int frame, const SplitSpec& split, std::uint32_t seed);

// The frames of `frames` (order kept) that split_of assigns to `name`.
std::vector<int> frames_of_split(const std::vector<int>& frames, const SplitSpec& split, std::uint32_t seed,
                                 SplitName name);

}  // namespace flythrough
