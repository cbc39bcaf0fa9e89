// PNG output through Debian's libstb (which carries stb_image_write's implementation).
#include "sharplines/atomic_file.hpp"
#include "sharplines/error.hpp"
#include "sharplines/render.hpp"

#include <stb_image_write.h>

namespace sharplines {

namespace fs = std::filesystem;

static void append(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<unsigned char>*>(context);
  out->insert(out->end(), static_cast<unsigned char*>(data), static_cast<unsigned char*>(data) + size);
}

void write_png(const fs::path& path, const Image& image, StagedFiles* staged) {
  std::vector<unsigned char> bytes;
  if (image.width <= 0 || image.height <= 0 ||
      !stbi_write_png_to_func(append, &bytes, image.width, image.height, 3, image.rgb.data(), image.width * 3))
    throw InputError(path.string(), "cannot encode the image as PNG");
  const std::string_view content(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  if (staged)
    staged->write(path, content);
  else
    write_file_atomically(path, content);
}

}  // namespace sharplines
