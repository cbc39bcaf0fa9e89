#include "io/io_util.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <system_error>
#include <utility>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

namespace sharplines::io_detail {

namespace fs = std::filesystem;

FileBuffer& FileBuffer::operator=(FileBuffer&& o) noexcept {
  if (this != &o) {
    this->~FileBuffer();
    data_ = std::exchange(o.data_, nullptr);
    size_ = std::exchange(o.size_, 0);
    mapped_ = std::exchange(o.mapped_, false);
    owned_ = std::move(o.owned_);
  }
  return *this;
}

FileBuffer::~FileBuffer() {
  if (mapped_) ::munmap(const_cast<char*>(data_), size_);
  mapped_ = false;
  data_ = nullptr;
}

FileBuffer read_whole_file(const fs::path& path) {
  const std::string name = path.string();
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec || !fs::exists(status)) throw InputError(name, "file does not exist");
  if (fs::is_directory(status)) throw InputError(name, "is a folder, not a file");
  if (!fs::is_regular_file(status)) throw InputError(name, "not a regular file");
  const int fd = ::open(name.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw InputError(name, std::string("cannot open: ") + std::strerror(errno));
  // The size comes from the open file, so a concurrent rename cannot mislead us.
  struct stat st {};
  if (::fstat(fd, &st) != 0 || st.st_size < 0) {
    ::close(fd);
    throw InputError(name, "cannot tell its size");
  }
  FileBuffer buf;
  buf.size_ = static_cast<std::size_t>(st.st_size);
  if (buf.size_ == 0) {
    ::close(fd);
    throw InputError(name, "empty file");
  }
  void* m = ::mmap(nullptr, buf.size_, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
  if (m != MAP_FAILED) {
    buf.data_ = static_cast<const char*>(m);
    buf.mapped_ = true;
    ::close(fd);
    return buf;
  }
  buf.owned_ = std::make_unique_for_overwrite<char[]>(buf.size_);
  std::size_t got = 0;
  while (got < buf.size_) {
    const ssize_t r = ::read(fd, buf.owned_.get() + got, buf.size_ - got);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) break;
    got += static_cast<std::size_t>(r);
  }
  ::close(fd);
  if (got != buf.size_) throw InputError(name, "read error (the file shrank while being read?)");
  buf.data_ = buf.owned_.get();
  return buf;
}

FileBuffer read_stdin(const std::string& name) {
  std::string data;
  char chunk[1 << 16];
  for (;;) {
    const ssize_t r = ::read(STDIN_FILENO, chunk, sizeof chunk);
    if (r < 0 && errno == EINTR) continue;
    if (r < 0) throw InputError(name, std::string("cannot read: ") + std::strerror(errno));
    if (r == 0) break;
    data.append(chunk, static_cast<std::size_t>(r));
  }
  if (data.empty()) throw InputError(name, "empty input");
  FileBuffer buf;
  buf.size_ = data.size();
  buf.owned_ = std::make_unique_for_overwrite<char[]>(buf.size_);
  std::memcpy(buf.owned_.get(), data.data(), buf.size_);
  buf.data_ = buf.owned_.get();
  return buf;
}

std::string lower_extension(const fs::path& path) {
  std::string ext = path.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

PointsWithProperty finish_points(RawPoints raw, const std::string& file,
                                 const ReadOptions& options, ReadStats* stats) {
  const bool with_property = !raw.property.empty();
  // Compact only from the first dropped row on: the common all-finite cloud is not copied.
  std::size_t kept = 0;
  while (kept < raw.points.size() && raw.points[kept].allFinite()) ++kept;
  for (std::size_t i = kept; i < raw.points.size(); ++i) {
    if (!raw.points[i].allFinite()) continue;
    raw.points[kept] = raw.points[i];
    if (with_property) raw.property[kept] = raw.property[i];
    ++kept;
  }
  const std::uint64_t dropped = raw.points.size() - kept;
  if (dropped > 0 && options.strict)
    throw InputError(file, std::to_string(dropped) + " point" + (dropped == 1 ? "" : "s") +
                               " with NaN or infinite coordinates (strict mode)");
  raw.points.resize(kept);
  if (with_property) raw.property.resize(kept);
  if (stats) stats->dropped_non_finite += dropped;
  if (kept == 0)
    throw InputError(file, dropped > 0 ? "no points (all " + std::to_string(dropped) +
                                             " have NaN or infinite coordinates)"
                                       : std::string("no points"));
  PointsWithProperty out;
  out.cloud.points = std::move(raw.points);
  out.property = std::move(raw.property);
  return out;
}

}  // namespace sharplines::io_detail
