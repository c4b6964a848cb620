#include "scene/detail/image_decoding.h"

#include "scene/detail/png_inflate.h"
#include "scene/detail/webp.h"

#include <stb/stb_image.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <limits>
#include <new>
#include <optional>
#include <string>
#include <thread>

namespace flythrough::detail {
namespace {

constexpr std::size_t kDecodePeakFactor = 3;

std::string image_label(const tinygltf::Image& image, const std::string& where) {
  return "'" +
         (!image.name.empty()                                      ? image.name
          : !image.uri.empty() && image.uri.rfind("data:", 0) != 0 ? image.uri
                                                                   : where) +
         "'";
}

// Why a PNG must not reach stb_image: its pixel stream inflates past what its header declares (a
// zlib bomb, which stb_image would inflate in full outside the budget); "" when it may.
std::string inflate_refusal(const std::vector<unsigned char>& encoded) {
  const std::optional<std::uint64_t> declared = png_declared_inflated_bytes(encoded.data(), encoded.size());
  if (!declared || !png_inflates_beyond(encoded.data(), encoded.size(), *declared + kPngInflateSlack)) return "";
  return "its pixel data inflates to more than the " + std::to_string(*declared) + " bytes its header declares";
}

// Decodes the queued images on up to `threads` threads (stb_image keeps no shared state we use).
void decode_pending(std::vector<PendingImage>& pending, unsigned threads) {
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    stbi_set_flip_vertically_on_load_thread(0);  // rows top to bottom, whatever others set globally
    for (std::size_t i = next++; i < pending.size(); i = next++) {
      PendingImage& p = pending[i];
      if (is_webp(p.encoded.data(), p.encoded.size())) {
        webp_decode(p.encoded.data(), p.encoded.size(), p.rgba, p.width, p.height, p.failure);
        std::vector<unsigned char>().swap(p.encoded);
        continue;
      }
      if (const std::string bomb = inflate_refusal(p.encoded); !bomb.empty()) {
        p.failure = bomb;
        std::vector<unsigned char>().swap(p.encoded);
        continue;
      }
      int comp = 0;
      stbi_uc* px =
          stbi_load_from_memory(p.encoded.data(), static_cast<int>(p.encoded.size()), &p.width, &p.height, &comp, 4);
      if (px == nullptr) {
        const char* why = stbi_failure_reason();
        p.failure = why ? why : "unknown error";
        continue;
      }
      // An exception must not leave a worker thread (std::terminate): the budget makes this rare.
      try {
        p.rgba.assign(px, px + std::size_t(p.width) * std::size_t(p.height) * 4);
      } catch (const std::bad_alloc&) {
        p.failure = "out of memory";
      }
      stbi_image_free(px);
      std::vector<unsigned char>().swap(p.encoded);
    }
  };
  const unsigned n = std::max(1u, std::min<unsigned>(threads, static_cast<unsigned>(pending.size())));
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < n; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
}

// stb_image's "unknown image type" for a PNG whose header it refused: the declared size, when that
// is why (stb refuses more than 2^30 bytes of pixels).
std::string refusal_reason(const unsigned char* bytes, int size) {
  const char* why = stbi_failure_reason();
  static constexpr unsigned char kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (bytes != nullptr && size >= 24 && std::equal(kPng, kPng + 8, bytes)) {
    auto be32 = [&](int at) {
      return std::uint64_t(bytes[at]) << 24 | std::uint64_t(bytes[at + 1]) << 16 | std::uint64_t(bytes[at + 2]) << 8 |
             bytes[at + 3];
    };
    const std::uint64_t w = be32(16), h = be32(20);
    if (w * h * 4 > (std::uint64_t(1) << 30)) {
      return "PNG declares " + std::to_string(w) + "x" + std::to_string(h) + " pixels, too large to decode";
    }
  }
  return why ? why : "unknown format";
}

// A KTX2 container (its 12-byte identifier), or an image declared image/ktx2.
bool is_ktx2(const tinygltf::Image& image, const unsigned char* bytes, int size) {
  static constexpr unsigned char kKtx2[12] = {0xAB, 'K', 'T', 'X', ' ', '2', '0', 0xBB, '\r', '\n', 0x1A, '\n'};
  return image.mimeType == "image/ktx2" || (bytes != nullptr && size >= 12 && std::equal(kKtx2, kKtx2 + 12, bytes));
}

}  // namespace

bool queue_image(tinygltf::Image* image, const int index, std::string* err, std::string*, int, int,
                 const unsigned char* bytes, int size, void* user) {
  ImageDecoding& d = *static_cast<ImageDecoding*>(user);
  const bool known = index >= 0 && static_cast<std::size_t>(index) < d.warned->size();
  if (!d.decode) {
    if (known) (*d.warned)[static_cast<std::size_t>(index)] = true;  // skipped on request: no warning
    return true;
  }
  const std::string where = indexed("images", static_cast<std::size_t>(std::max(index, 0)));
  auto undecodable = [&](const std::string& why) {
    d.ctx->warn(where, image_label(*image, where) + " cannot be decoded (" + why + "); using the fallback checker");
    if (known) (*d.warned)[static_cast<std::size_t>(index)] = true;
    return true;
  };
  int w = 0, h = 0, comp = 0;
  if (is_ktx2(*image, bytes, size)) {
    // KHR_texture_basisu's images: the converter warns once and draws the texture's fallback image.
    if (known) (*d.warned)[static_cast<std::size_t>(index)] = true;
    return true;
  }
  const bool webp = bytes != nullptr && size > 0 && is_webp(bytes, static_cast<std::size_t>(size));
  if (webp && !webp_size(bytes, static_cast<std::size_t>(size), w, h)) return undecodable("libwebp refuses its header");
  if (!webp && (bytes == nullptr || size <= 0 || !stbi_info_from_memory(bytes, size, &w, &h, &comp))) {
    return undecodable(refusal_reason(bytes, size));
  }
  if (w <= 0 || h <= 0) return undecodable("zero size");
  const std::uint64_t pixels = std::uint64_t(w) * std::uint64_t(h);
  if (pixels > std::numeric_limits<std::size_t>::max() / 16) return undecodable("absurd size");
  // Counted three times before decoding: stb_image's working buffers (a JPEG's component planes, a
  // PNG's inflated rows) and its output are alive while we copy the output into the kept pixels,
  // and images decode in parallel, so the transient peak is charged as if it lasted.
  Status charged = d.ctx->charge(static_cast<std::size_t>(pixels) * 4 * kDecodePeakFactor, where,
                                 "decoding image " + std::to_string(w) + "x" + std::to_string(h));
  if (!charged) {
    if (err) *err += charged.error().what;
    if (!d.error) d.error = std::move(charged.error());
    return false;
  }
  // Our copy of the encoded bytes, and stb_image's of a PNG's IDAT chunks (at most as large).
  if (Status copy = d.ctx->charge(2 * static_cast<std::size_t>(size), where, "the encoded image"); !copy) {
    if (err) *err += copy.error().what;
    if (!d.error) d.error = std::move(copy.error());
    return false;
  }
  PendingImage p;
  p.index = index;
  p.encoded.assign(bytes, bytes + size);
  d.pending.push_back(std::move(p));
  return true;
}

void decode_images(LoadContext& ctx, ImageDecoding& decoding, tinygltf::Model& model, std::vector<bool>& image_warned) {
  const unsigned threads = ctx.options.image_threads > 0 ? static_cast<unsigned>(ctx.options.image_threads)
                                                         : std::max(1u, std::thread::hardware_concurrency());
  decode_pending(decoding.pending, threads);
  for (PendingImage& p : decoding.pending) {
    tinygltf::Image& image = model.images[static_cast<std::size_t>(p.index)];
    const std::string where = indexed("images", static_cast<std::size_t>(p.index));
    if (!p.failure.empty()) {
      ctx.warn(where, image_label(image, where) + " cannot be decoded (" + p.failure + "); using the fallback checker");
      image_warned[static_cast<std::size_t>(p.index)] = true;
      continue;
    }
    image.image = std::move(p.rgba);
    image.width = p.width;
    image.height = p.height;
    image.component = 4;
    image.bits = 8;
    image.pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
  }
  decoding.pending.clear();
}

}  // namespace flythrough::detail
