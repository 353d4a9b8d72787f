/** @file
 * Where the shipped data are (templates, the design and structure libraries, tasks, the viewer):
 * found at run time, so that an installed prefix still works after it is moved (docs/packaging.md,
 * "Where the data are found").
 */
#pragma once

#include <filesystem>
#include <optional>
#include <string_view>

namespace rampart {

/**
 * The installed `share/rampart/<sub>` beside the file this code runs from: the executable (bin/),
 * or the shared object rampart's static libraries are linked into (the Python extension, in
 * lib/pythonX.Y/site-packages/rampart/). The first of that file's directory's parents, one to four
 * levels up, that holds a directory `share/rampart/<sub>`; nullopt when none does (a program of
 * the build tree, or one outside the prefix).
 */
std::optional<std::filesystem::path> RelocatedDataDir(std::string_view sub);

/**
 * Registers the `share/rampart` of the installed package a program was built against. The package
 * (rampartConfig.cmake) compiles a call of it into every program that links a rampart target, with
 * the directory find_package(rampart) found, so that a program outside the prefix finds the data
 * of a moved prefix too. @returns true (for a static initializer).
 */
bool SetPackageDataDir(const std::filesystem::path& share_rampart);
/** The directory SetPackageDataDir registered, if any. */
std::optional<std::filesystem::path> PackageDataDir();

/**
 * The directory of the shipped data @p sub ("templates", "library", ...), the first of: the
 * environment variable @p env_var when set and not empty; RelocatedDataDir(sub); the package's
 * `share/rampart/<sub>` (SetPackageDataDir) when it exists; @p source_dir (the source tree's
 * data/<sub>, compiled in) when it exists; else @p installed_dir (the configured prefix's, compiled
 * in), whether it exists or not, so that the error names it.
 */
std::filesystem::path ShippedDataDir(const char* env_var, std::string_view sub,
                                     const std::filesystem::path& source_dir,
                                     const std::filesystem::path& installed_dir);

}  // namespace rampart
