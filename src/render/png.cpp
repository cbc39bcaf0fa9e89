// PNG output through Debian's libstb (which carries stb_image_write's implementation).
#include "sharplines/error.hpp"
#include "sharplines/render.hpp"

#include <stb_image_write.h>

#include <fstream>
#include <unistd.h>

namespace sharplines {

namespace fs = std::filesystem;

static void append(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<unsigned char>*>(context);
  out->insert(out->end(), static_cast<unsigned char*>(data), static_cast<unsigned char*>(data) + size);
}

void write_png(const fs::path& path, const Image& image) {
  std::vector<unsigned char> bytes;
  if (image.width <= 0 || image.height <= 0 ||
      !stbi_write_png_to_func(append, &bytes, image.width, image.height, 3, image.rgb.data(), image.width * 3))
    throw InputError(path.string(), "cannot encode the image as PNG");
  // Beside the target, then renamed: a failed write never leaves a partial picture.
  const fs::path tmp = path.string() + ".tmp-" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(path.string(), "cannot write (output folder missing or not writable)");
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out) {
      std::error_code ec;
      fs::remove(tmp, ec);
      throw InputError(path.string(), "write failed (disk full?)");
    }
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw InputError(path.string(), "cannot rename the temporary file into place");
  }
}

}  // namespace sharplines
