#include "scene/detail/prepare.h"

#include "base/file_uri.h"
#include "base/input_file.h"

#include <algorithm>
#include <limits>

namespace flythrough::detail {
namespace {

std::string shortened(const std::string& s) {
  constexpr std::size_t kShown = 80;  // data URIs can be megabytes long
  return s.size() <= kShown ? s : s.substr(0, kShown) + "...";
}

std::string over_data_uri_limit(std::size_t decoded, std::size_t limit) {
  return "data URI decodes to " + std::to_string(decoded) + " bytes, over the " + std::to_string(limit) +
         "-byte data URI limit";
}

// A buffer held in a data: URI: its decoded size must match byteLength and fit the limits.
Status prepare_data_buffer(LoadContext& ctx, const std::string& uri, std::size_t length, const std::string& where) {
  if (!is_tinygltf_data_uri(uri)) {
    return ctx.fail(where, "data URI '" + shortened(uri) + "' is not base64 application/octet-stream or gltf-buffer");
  }
  const std::size_t decoded = data_uri_decoded_size(uri);
  if (decoded > ctx.options.max_data_uri_bytes)
    return ctx.fail(where, over_data_uri_limit(decoded, ctx.options.max_data_uri_bytes));
  if (decoded != length) {
    return ctx.fail(
        where, "data URI decodes to " + std::to_string(decoded) + " bytes but byteLength is " + std::to_string(length));
  }
  return ctx.charge(length, where, "buffer");
}

// Symlinks (of the file or of a folder on the way) are resolved, and the real file must lie inside
// the real scene folder, so that a link cannot serve a file from anywhere; the options opt out.
Status inside_scene_folder(const LoadContext& ctx, const std::filesystem::path& file,
                           const std::filesystem::path& base_dir, const std::string& where) {
  if (ctx.options.allow_outside_uris || ctx.options.allow_outside_links) return {};
  if (Status inside = check_inside_folder(file, base_dir); !inside) return ctx.fail(where, inside.error().what);
  return {};
}

Status prepare_buffer(LoadContext& ctx, const ScannedBuffer& b, std::size_t i, bool binary, std::size_t bin_size,
                      const std::filesystem::path& base_dir, ServedFiles& served) {
  const SceneLoadOptions& opt = ctx.options;
  const std::string where = indexed("buffers", i);
  if (!b.byte_length.present) return ctx.fail(where, "byteLength is missing");
  if (!b.byte_length.valid || b.byte_length.value == 0) {
    return ctx.fail(where, "byteLength must be a positive integer");
  }
  if (b.byte_length.value > opt.max_bytes) {
    return ctx.fail(where, "byteLength " + std::to_string(b.byte_length.value) + " exceeds the " +
                               std::to_string(opt.max_bytes) + "-byte load limit");
  }
  const std::size_t length = static_cast<std::size_t>(b.byte_length.value);
  if (!b.uri) {
    if (!binary || i != 0) return ctx.fail(where, "has no uri (only the first buffer of a .glb may use the BIN chunk)");
    if (length > bin_size) {
      return ctx.fail(where, "byteLength " + std::to_string(length) + " exceeds the GLB BIN chunk (" +
                                 std::to_string(bin_size) + " bytes)");
    }
    return ctx.charge(length, where, "buffer");
  }
  const std::string& uri = *b.uri;
  if (is_data_uri(uri)) return prepare_data_buffer(ctx, uri, length, where);
  const Result<std::filesystem::path> r = resolve_file_uri(uri, base_dir, opt.allow_outside_uris);
  if (!r) return ctx.fail(where, r.error().what);
  if (Status inside = inside_scene_folder(ctx, *r, base_dir, where); !inside) return inside;
  Result<std::vector<unsigned char>> bytes = read_file(ctx, *r, where, "buffer", length);
  if (!bytes) return fail(std::move(bytes.error()));
  serve(served, uri, std::move(*bytes));
  return {};
}

Status prepare_view(const LoadContext& ctx, const JsonScan& scan, std::size_t i) {
  const ScannedView& v = scan.views[i];
  const std::string where = indexed("bufferViews", i);
  if (!v.buffer.present || !v.buffer.valid) return ctx.fail(where, "buffer must be a non-negative integer");
  if (v.buffer.value >= scan.buffers.size()) {
    return ctx.fail(where, "buffer " + std::to_string(v.buffer.value) + " does not exist (" +
                               std::to_string(scan.buffers.size()) + " buffers)");
  }
  if (!v.byte_length.present || !v.byte_length.valid || v.byte_length.value == 0) {
    return ctx.fail(where, "byteLength must be a positive integer");
  }
  if (v.byte_offset.present && !v.byte_offset.valid)
    return ctx.fail(where, "byteOffset must be a non-negative integer");
  const std::uint64_t buffer_length = scan.buffers[v.buffer.value].byte_length.value;
  const std::uint64_t offset = v.byte_offset.value, length = v.byte_length.value;
  if (offset > buffer_length || length > buffer_length - offset) {
    return ctx.fail(where, "byteOffset " + std::to_string(offset) + " + byteLength " + std::to_string(length) +
                               " is past the end of buffers[" + std::to_string(v.buffer.value) + "] (" +
                               std::to_string(buffer_length) + " bytes)");
  }
  return {};
}

Status prepare_image(LoadContext& ctx, const JsonScan& scan, std::size_t i, const std::filesystem::path& base_dir,
                     ServedFiles& served, std::vector<bool>& image_warned) {
  const SceneLoadOptions& opt = ctx.options;
  const ScannedImage& im = scan.images[i];
  const std::string where = indexed("images", i);
  if (im.buffer_view.present) {
    if (!im.buffer_view.valid || im.buffer_view.value >= scan.views.size()) {
      return ctx.fail(where, "bufferView " + std::to_string(im.buffer_view.value) + " does not exist (" +
                                 std::to_string(scan.views.size()) + " buffer views)");
    }
    return {};
  }
  if (!im.uri) return {};  // tinygltf reports an image with neither uri nor bufferView
  const std::string& uri = *im.uri;
  if (is_data_uri(uri)) {
    const std::size_t decoded = data_uri_decoded_size(uri);
    if (decoded > opt.max_data_uri_bytes) return ctx.fail(where, over_data_uri_limit(decoded, opt.max_data_uri_bytes));
    if (!is_tinygltf_data_uri(uri)) {
      ctx.warn(where, "data URI '" + shortened(uri) + "' is not a supported image type; using the fallback checker");
      image_warned[i] = true;
    }
    return {};
  }
  const Result<std::filesystem::path> r = resolve_file_uri(uri, base_dir, opt.allow_outside_uris);
  if (!r) return ctx.fail(where, r.error().what);
  if (!opt.load_images) {
    image_warned[i] = true;
    return {};
  }
  if (Status inside = inside_scene_folder(ctx, *r, base_dir, where); !inside) return inside;
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(*r, ec);
  if (!std::filesystem::is_regular_file(status)) {
    const std::string what = std::filesystem::exists(status) ? "is " + file_kind(status.type()) : "not found";
    ctx.warn(where, "image file '" + r->string() + "' " + what + "; using the fallback checker");
    image_warned[i] = true;
    return {};
  }
  Result<std::vector<unsigned char>> bytes = read_file(ctx, *r, where, "image file", std::nullopt);
  if (!bytes) return fail(std::move(bytes.error()));
  serve(served, uri, std::move(*bytes));
  return {};
}

}  // namespace

Result<std::vector<unsigned char>> read_file(LoadContext& ctx, const std::filesystem::path& path,
                                             const std::string& where, const std::string& purpose,
                                             std::optional<std::size_t> limit) {
  // The scene file itself is the message's FILE, so its I/O errors say "file" for WHERE (as path
  // files do) and leave the name out; a buffer or image names its own path, made one line.
  const bool itself = where.empty();
  const std::string at = itself ? "file" : where;
  const std::string named = itself ? "" : " '" + one_line(path.string()) + "'";
  // Opened once and checked on the descriptor (base/input_file.h): nothing can swap the file
  // between the kind check and the read, and a FIFO is refused without waiting for a writer.
  Result<InputFile> in = open_input_file(path.string());
  if (!in) {
    const std::string& what = in.error().what;
    if (what.rfind("is ", 0) == 0) return ctx.fail(at, (itself ? "" : named.substr(1) + " ") + what);
    std::error_code ec;
    const bool missing = !std::filesystem::exists(path, ec) && !ec;
    return ctx.fail(at, "cannot open" + named + ": " + (missing ? std::string("no such file") : what.substr(13)));
  }
  const std::uint64_t size = in->size();
  if (limit && size < *limit) {
    return ctx.fail(where, "'" + one_line(path.string()) + "' has " + std::to_string(size) +
                               " bytes but byteLength is " + std::to_string(*limit) + " (truncated file?)");
  }
  const std::uint64_t wanted = limit ? *limit : size;
  if (wanted > std::numeric_limits<std::size_t>::max()) return ctx.fail(where, "file too large");
  if (Status charged = ctx.charge(static_cast<std::size_t>(wanted), where, purpose); !charged) {
    return fail(std::move(charged.error()));
  }
  std::vector<unsigned char> out(static_cast<std::size_t>(wanted));
  const std::size_t done = read_fully(in->fd(), out.data(), out.size());
  if (done != wanted) {
    return ctx.fail(where, "could only read " + std::to_string(done) + " of " + std::to_string(wanted) +
                               " bytes from '" + one_line(path.string()) + "'");
  }
  return out;
}

Status prepare(LoadContext& ctx, const JsonScan& scan, bool binary, std::size_t bin_size,
               const std::filesystem::path& base_dir, ServedFiles& served, std::vector<bool>& image_warned) {
  for (std::size_t i = 0; i < scan.buffers.size(); ++i) {
    if (Status s = prepare_buffer(ctx, scan.buffers[i], i, binary, bin_size, base_dir, served); !s) return s;
  }
  for (std::size_t i = 0; i < scan.views.size(); ++i) {
    if (Status s = prepare_view(ctx, scan, i); !s) return s;
  }
  image_warned.assign(scan.images.size(), false);
  for (std::size_t i = 0; i < scan.images.size(); ++i) {
    if (Status s = prepare_image(ctx, scan, i, base_dir, served, image_warned); !s) return s;
  }
  return {};
}

}  // namespace flythrough::detail
