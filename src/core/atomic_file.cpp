#include "sharplines/atomic_file.hpp"

#include "sharplines/error.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <system_error>

#include <unistd.h>

namespace sharplines {

namespace fs = std::filesystem;

void write_file_atomically(const fs::path& target, std::string_view content) {
  const std::string name = target.string();
  const fs::path folder = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) throw InputError(name, "output folder does not exist");
  if (fs::is_directory(target, ec)) throw InputError(name, "is a folder");

  fs::path tmp = target;
  tmp += ".tmp-" + std::to_string(::getpid());
  std::FILE* f = std::fopen(tmp.string().c_str(), "wb");
  if (!f) throw InputError(name, std::string("cannot write: ") + std::strerror(errno));
  bool ok = std::fwrite(content.data(), 1, content.size(), f) == content.size();
  ok = (std::fflush(f) == 0) && ok;
  const int saved_errno = errno;
  ok = (std::fclose(f) == 0) && ok;
  if (!ok) {
    fs::remove(tmp, ec);
    throw InputError(name, std::string("write failed: ") + std::strerror(saved_errno));
  }
  fs::rename(tmp, target, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw InputError(name, "cannot rename the temporary file onto it: " + ec.message());
  }
}

}  // namespace sharplines
