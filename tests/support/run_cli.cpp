#include "support/run_cli.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/test_support.hpp"

namespace rampart::testing {

namespace {
std::string Quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}
std::string Slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
}  // namespace

CliResult RunCli(const std::vector<std::string>& args) {
  static int counter = 0;
  std::string name = ".cli-";
  name += std::to_string(::getpid());
  name += "-";
  name += std::to_string(counter++);
  const std::filesystem::path dir = std::filesystem::path(RAMPART_BINARY_DIR) / "test-tmp" / name;
  std::filesystem::create_directories(dir);
  std::string cmd = Quote(std::string(RAMPART_BINARY_DIR) + "/bin/rampart");
  for (const auto& a : args) {
    cmd += ' ';
    cmd += Quote(a);
  }
  cmd += " >";
  cmd += Quote((dir / "out").string());
  cmd += " 2>";
  cmd += Quote((dir / "err").string());
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = Slurp(dir / "out");
  r.err = Slurp(dir / "err");
  std::filesystem::remove_all(dir);
  return r;
}

}  // namespace rampart::testing
