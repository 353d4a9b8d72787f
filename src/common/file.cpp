#include "rampart/common/file.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <sstream>

#include "rampart/common/error.hpp"

namespace fs = std::filesystem;

namespace rampart {

void RequireRegularFile(const fs::path& path) {
  std::error_code ec;
  const auto status = fs::status(path, ec);
  RAMPART_THROW_IF(!fs::exists(status), SourceLocation{path.string()}, "no such file");
  RAMPART_THROW_IF(fs::is_directory(status), SourceLocation{path.string()},
                   "is a directory, expected a file");
}

std::string ReadFileToString(const fs::path& path) {
  RequireRegularFile(path);
  std::ifstream in(path, std::ios::binary);
  RAMPART_THROW_IF(!in, SourceLocation{path.string()}, "cannot open for reading: {}",
                   std::strerror(errno));
  std::ostringstream ss;
  ss << in.rdbuf();
  RAMPART_THROW_IF(in.bad(), SourceLocation{path.string()}, "read error");
  return std::move(ss).str();
}

std::string LowerExtension(const fs::path& path) {
  std::string ext = path.extension().string();
  if (!ext.empty() && ext[0] == '.') ext.erase(0, 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

AtomicFile::AtomicFile(fs::path target) : target_(std::move(target)) {
  static std::atomic<unsigned> counter{0};
  if (target_.has_parent_path()) {
    std::error_code ec;
    fs::create_directories(target_.parent_path(), ec);
    RAMPART_THROW_IF(ec, SourceLocation{target_.string()}, "cannot create directory {}: {}",
                     target_.parent_path().string(), ec.message());
  }
  temp_ = target_;
  temp_ += ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    std::error_code ec;
    fs::remove(temp_, ec);
  }
}

void AtomicFile::Commit() {
  std::error_code ec;
  fs::rename(temp_, target_, ec);
  RAMPART_THROW_IF(ec, SourceLocation{target_.string()}, "cannot write: {}", ec.message());
  committed_ = true;
}

void WriteFileAtomically(const fs::path& path, std::string_view contents) {
  WriteFileAtomically(path, [&](std::ostream& os) { os.write(contents.data(), contents.size()); });
}

void WriteFileAtomically(const fs::path& path, const std::function<void(std::ostream&)>& fill) {
  AtomicFile file(path);
  {
    std::ofstream os(file.temp_path(), std::ios::binary | std::ios::trunc);
    RAMPART_THROW_IF(!os, SourceLocation{path.string()}, "cannot open for writing: {}",
                     std::strerror(errno));
    fill(os);
    os.flush();
    RAMPART_THROW_IF(!os, SourceLocation{path.string()}, "write failed: {}", std::strerror(errno));
  }
  file.Commit();
}

}  // namespace rampart
