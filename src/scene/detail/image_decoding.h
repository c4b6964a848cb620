// Image decoding for one load (internal to src/scene): tinygltf hands each image's encoded bytes to
// queue_image, which checks the header and charges the decoded size; decode_images then decodes them
// all in parallel with stb_image and stores the pixels in the model, warning about any that fail.
//
//   ImageDecoding decoding{&ctx, &image_warned, ctx.options.load_images, {}, {}};
//   loader.SetImageLoader(&queue_image, &decoding);
//   ... loader.LoadASCIIFromString(&model, ...) ...
//   if (decoding.error) return fail(*decoding.error);  // the budget refused an image
//   decode_images(ctx, decoding, model, image_warned);
#pragma once

#include "scene/detail/load_context.h"
#include "scene/detail/tinygltf_config.h"

#include <optional>
#include <string>
#include <vector>

namespace flythrough::detail {

// An image tinygltf handed over, waiting to be decoded (in parallel, after parsing).
struct PendingImage {
  int index = 0;
  std::vector<unsigned char> encoded;
  std::vector<unsigned char> rgba;  // filled by decode_pending
  int width = 0, height = 0;
  std::string failure;  // why stb_image could not decode it
};

struct ImageDecoding {
  LoadContext* ctx = nullptr;
  std::vector<bool>* warned = nullptr;
  bool decode = true;
  std::vector<PendingImage> pending;
  // Why queue_image refused an image (the memory budget), kept here because tinygltf's callback
  // can hand back only a bool and text; the first refusal stops tinygltf's load.
  std::optional<Error> error;
};

// tinygltf's image hook (`user` is an ImageDecoding). An undecodable image is a warning (the
// converter substitutes the fallback); only exceeding the memory budget fails the load.
bool queue_image(tinygltf::Image* image, int index, std::string* err, std::string* warn, int req_width, int req_height,
                 const unsigned char* bytes, int size, void* user);

// Decodes the queued images on ctx.options.image_threads threads (0: one per hardware thread) and
// moves their pixels into `model`; images that fail are warned about and marked in `image_warned`.
void decode_images(LoadContext& ctx, ImageDecoding& decoding, tinygltf::Model& model, std::vector<bool>& image_warned);

}  // namespace flythrough::detail
