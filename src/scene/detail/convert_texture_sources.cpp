// The image a texture draws when an extension names another source: EXT_texture_webp's WebP image
// (decoded by libwebp, preferred over the core source), and KHR_texture_basisu's KTX2 image, which
// no Debian 12 library decodes: one warning per load, and the texture's core source (the file's
// fallback PNG or JPEG) when it has one, else the fallback checker.
#include "scene/detail/converter.h"

namespace flythrough::detail {

// The image texture `t` draws: EXT_texture_webp's source when valid, else the core source.
int Converter::texture_source(const tinygltf::Texture& t, const std::string& where) {
  if (const auto webp = t.extensions.find("EXT_texture_webp"); webp != t.extensions.end()) {
    const std::optional<int> s = integer(member(webp->second, "source"));
    if (!s || *s < 0) {
      ctx_.warn(where + ".extensions.EXT_texture_webp", "source must be an image index; ignored");
    } else {
      return *s;  // checked against the images by the caller
    }
  }
  if (t.extensions.count("KHR_texture_basisu") != 0 && !warned_basisu_) {
    warned_basisu_ = true;
    ctx_.warn(where + ".extensions.KHR_texture_basisu",
              "KTX2 / Basis Universal images cannot be decoded (no Debian 12 library); textures draw their "
              "fallback source image where the file gives one (said once per file)");
  }
  return t.source;
}

}  // namespace flythrough::detail
