// Fuzzes the task language compiler (src/task): any text must compile or throw InputError, never
// crash; a compiled task must also print in both slugs formats.
#include <cstdint>
#include <string>

#include "rampart/common/error.hpp"
#include "rampart/task/task.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const rampart::task::CompiledTask t = rampart::task::CompileTask(text, "fuzz.task");
    (void)rampart::task::ToSlugsin(t.spec);
    (void)rampart::task::ToStructuredSlugs(t.spec);
  } catch (const rampart::InputError&) {
  }
  return 0;
}
