/** @file
 * Files: reading whole files with clear errors, and writing outputs atomically.
 *
 * Every output rampart writes goes to a temporary file beside the target and is renamed over it
 * only when complete, so a failed or interrupted command never leaves a partial output behind.
 */
#pragma once

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <string_view>

namespace rampart {

/** Reads a whole file. @throws InputError naming the file if it is missing, a directory or
 * unreadable. */
std::string ReadFileToString(const std::filesystem::path& path);

/** Throws InputError naming @p path unless it exists and is a regular file. */
void RequireRegularFile(const std::filesystem::path& path);

/** Lower-case extension without the dot ("yaml" for "a/b.YAML"); empty if none. */
std::string LowerExtension(const std::filesystem::path& path);

/**
 * A temporary file that becomes @p target on Commit(). If Commit() is never called (an exception,
 * an early return) the destructor removes the temporary. The parent directory is created if
 * missing.
 *
 * @code
 *   AtomicFile out(path);
 *   WriteSomething(out.temp_path());
 *   out.Commit();
 * @endcode
 */
class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path target);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  /** Where to write; on the same file system as the target so that rename is atomic. */
  const std::filesystem::path& temp_path() const { return temp_; }
  const std::filesystem::path& target() const { return target_; }
  /** Renames the temporary over the target. @throws InputError if the rename fails. */
  void Commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path temp_;
  bool committed_ = false;
};

/** Writes @p contents to @p path atomically. */
void WriteFileAtomically(const std::filesystem::path& path, std::string_view contents);

/** Writes to @p path atomically through an ostream filled by @p fill. */
void WriteFileAtomically(const std::filesystem::path& path,
                         const std::function<void(std::ostream&)>& fill);

}  // namespace rampart
