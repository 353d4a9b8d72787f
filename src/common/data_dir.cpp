// The shipped data's directories, found relative to the running binary (data_dir.hpp).
#include "rampart/common/data_dir.hpp"

#include <dlfcn.h>
#include <link.h>

#include <cstdlib>
#include <mutex>
#include <string>
#include <system_error>

namespace rampart {

namespace fs = std::filesystem;

namespace {

/** An object of this library: dladdr names the file it was loaded from. */
const char kAnchor = 0;

/** The file this code was loaded from: the shared object that holds it, else (the executable,
 * whose link map has no name) /proc/self/exe. Empty when neither can be read. */
fs::path LoadedFrom() {
  Dl_info info{};
  void* extra = nullptr;
  std::error_code ec;
  if (dladdr1(&kAnchor, &info, &extra, RTLD_DL_LINKMAP) != 0 && extra != nullptr) {
    const auto* map = static_cast<const link_map*>(extra);
    if (map->l_name != nullptr && map->l_name[0] != '\0') {
      const fs::path p = fs::weakly_canonical(fs::absolute(map->l_name, ec), ec);
      if (!ec) return p;
    }
  }
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe;
}

struct Registered {
  std::mutex mu;
  std::optional<fs::path> dir;
};

Registered& PackageRegistry() {
  static Registered r;
  return r;
}

bool IsDirectory(const fs::path& p) {
  std::error_code ec;
  return !p.empty() && fs::is_directory(p, ec);
}

}  // namespace

std::optional<fs::path> RelocatedDataDir(std::string_view sub) {
  static const fs::path from = LoadedFrom();  // the file does not change while the process runs
  if (from.empty()) return std::nullopt;
  fs::path dir = from.parent_path();
  for (int up = 1; up <= 4 && dir.has_relative_path(); ++up) {
    dir = dir.parent_path();
    const fs::path candidate = dir / "share" / "rampart" / sub;
    if (IsDirectory(candidate)) return candidate;
  }
  return std::nullopt;
}

bool SetPackageDataDir(const fs::path& share_rampart) {
  Registered& r = PackageRegistry();
  std::lock_guard<std::mutex> lock(r.mu);
  r.dir = share_rampart;
  return true;
}

std::optional<fs::path> PackageDataDir() {
  Registered& r = PackageRegistry();
  std::lock_guard<std::mutex> lock(r.mu);
  return r.dir;
}

fs::path ShippedDataDir(const char* env_var, std::string_view sub, const fs::path& source_dir,
                        const fs::path& installed_dir) {
  if (const char* env = std::getenv(env_var); env && *env) return env;
  if (auto relocated = RelocatedDataDir(sub)) return *relocated;
  if (auto package = PackageDataDir(); package && IsDirectory(*package / sub))
    return *package / sub;
  if (IsDirectory(source_dir)) return source_dir;
  return installed_dir;
}

}  // namespace rampart
