// rampart-synth: `rampart synth` as a program of its own, linked against the synthesis module alone
// (BuDDy, fmt, spdlog, CLI11), so that it starts in milliseconds: the full `rampart` tool loads
// PCL, VTK, OctoMap and AprilTag at start-up (about 0.1 s of CPU before main), which a tool that
// synthesizes small specifications over and over (LTLMoP-style) should not pay.
//
//   rampart-synth SPEC [options]   ≡   rampart synth SPEC [options]
//
// Exit codes as rampart's: 0 for both verdicts, 2 bad input, 3 an internal error (a failed check).
#include <cstring>
#include <vector>

#include "entry.hpp"
#include "rampart/config.hpp"

int main(int argc, char** argv) {
  CLI::App app{"rampart-synth: GR(1) synthesis of a slugs specification (`rampart synth`)."};
  app.set_version_flag("--version", std::string("rampart-synth ") + RAMPART_VERSION);
  bool verbose = false;
  bool quiet = false;
  app.add_flag("-v,--verbose", verbose, "Print debug messages on stderr");
  app.add_flag("-q,--quiet", quiet, "Print only errors on stderr (no progress lines)");
  rampart::cli::Action action;
  rampart::cli::AddSynthCommands(app, &action);
  // every argument but the global flags belongs to the one subcommand
  std::vector<char*> args{argv[0]};
  int k = 1;
  for (; k < argc; ++k) {
    const char* a = argv[k];
    if (std::strcmp(a, "-q") && std::strcmp(a, "--quiet") && std::strcmp(a, "-v") &&
        std::strcmp(a, "--verbose") && std::strcmp(a, "--version"))
      break;
    args.push_back(argv[k]);
  }
  static char synth[] = "synth";
  if (k < argc) args.push_back(synth);
  for (; k < argc; ++k) args.push_back(argv[k]);
  if (args.size() == 1) args.push_back(synth);  // no arguments: the subcommand's own usage error
  return rampart::cli::ParseAndRun(app, static_cast<int>(args.size()), args.data(), action, quiet,
                                   verbose, "rampart-synth");
}
