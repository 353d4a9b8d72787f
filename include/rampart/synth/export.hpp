/** @file
 * Writing strategies: slugs' JSON (`--jsonOutput`), LTLMoP's `.aut` text, Graphviz DOT.
 *
 * JSON, as slugs writes it: `{"version": 0, "slugs": "0.0.1", "variables": [bit names], "nodes":
 * {"0":
 * {"rank": goal, "state": [0/1 per bit], "trans": [successor ids]}, …}}`. Counter-strategies add
 * `"env_goal"`, `"env_rank"` and `"system_stuck"` to each node.
 *
 * `.aut`, as slugs prints for LTLMoP: per state `State N with rank R -> <a:0, b:1, …>` then
 * `\tWith successors : 3, 4`.
 */
#pragma once

#include <filesystem>
#include <string>

#include "rampart/synth/spec.hpp"
#include "rampart/synth/strategy.hpp"

namespace rampart::synth {

std::string ToJson(const Strategy& s);
std::string ToAut(const Strategy& s);
/** Nodes labelled with decoded variable values and the goal; initial states drawn double. */
std::string ToDot(const Strategy& s, const Specification& spec);

/** Writes @p s atomically to @p path in the format its extension names (.json, .aut, .dot).
 * @throws InputError for another extension or an unwritable path. */
void WriteStrategy(const std::filesystem::path& path, const Strategy& s, const Specification& spec);

}  // namespace rampart::synth
