/** @file
 * Small text helpers shared by the writers of JSON and YAML files.
 */
#pragma once

#include <string>

namespace rampart {

/**
 * @p s as a double-quoted JSON string: quotes and backslashes escaped, control characters as \n, \t
 * or \u00XX. The result is also a valid YAML double-quoted scalar.
 */
std::string QuoteJson(const std::string& s);

}  // namespace rampart
