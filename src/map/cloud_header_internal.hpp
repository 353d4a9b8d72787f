// Header checks for PCD and PLY files, done before PCL's readers see a file.
//
// PCL 1.13's readers trust their input: an empty PCD or a PLY with a bogus header crashes them
// (found by fuzz/map_pcd_fuzz.cpp and fuzz/map_ply_fuzz.cpp). These checks parse the header by hand
// and make sure the data it promises is there, so that every file PCL reads is at least
// self-consistent.
#pragma once

#include <string>

namespace rampart::map::internal {

/** Returns an empty string when @p bytes is a self-consistent PCD file, the problem otherwise. */
std::string CheckPcdHeader(const std::string& bytes);

/** Returns an empty string when @p bytes is a self-consistent PLY file with x, y, z vertices. */
std::string CheckPlyHeader(const std::string& bytes);

}  // namespace rampart::map::internal
