// GlResult: what the render layer's fallible calls return, either a value or a one-line error saying
// what failed and why (the CLI prints it and exits 1). Nothing in src/render throws or aborts on a
// missing library, a refused context or a shader that does not compile.
//
//   flythrough::GlResult<flythrough::RenderTarget> r = flythrough::RenderTarget::create(ctx, desc);
//   if (!r) { std::cerr << "flythrough: " << r.error << "\n"; return 1; }
//   flythrough::RenderTarget target = std::move(*r);
#pragma once

#include <optional>
#include <string>
#include <utility>

namespace flythrough {

template <class T>
struct GlResult {
  std::optional<T> value;  // set on success
  std::string error;       // set (one line) exactly when value is not

  static GlResult success(T v) { return GlResult{std::move(v), {}}; }
  static GlResult failure(std::string what) { return GlResult{std::nullopt, std::move(what)}; }

  explicit operator bool() const { return value.has_value(); }
  T& operator*() { return *value; }
  const T& operator*() const { return *value; }
  T* operator->() { return &*value; }
  const T* operator->() const { return &*value; }
};

}  // namespace flythrough
