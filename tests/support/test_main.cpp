// main() for every rampart test binary: logging goes through a sink that counts warnings, and a
// listener fails any test that logged a warning it did not declare with
// rampart::testing::ExpectWarnings.
#include <gtest/gtest.h>
#include <spdlog/sinks/base_sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>

#include <mutex>

#include "support/test_support.hpp"

namespace rampart::testing {
void CountWarning();
}

namespace {

class CountingSink : public spdlog::sinks::base_sink<std::mutex> {
 protected:
  void sink_it_(const spdlog::details::log_msg& msg) override {
    if (msg.level >= spdlog::level::warn) rampart::testing::CountWarning();
  }
  void flush_() override {}
};

}  // namespace

// A failure added after a test ends fails the test binary, so the CTest entry of that test fails.
class WarningCheck : public ::testing::EmptyTestEventListener {
  void OnTestStart(const ::testing::TestInfo&) override { rampart::testing::ResetWarnings(); }
  void OnTestEnd(const ::testing::TestInfo& info) override {
    const int n = rampart::testing::WarningsSoFar();
    if (n > 0 && !info.result()->Failed()) {
      ADD_FAILURE() << info.test_suite_name() << "." << info.name() << " logged " << n
                    << " unexpected warning(s); wrap the call in rampart::testing::ExpectWarnings";
    }
  }
};

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  auto stderr_sink = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
  auto counting = std::make_shared<CountingSink>();
  auto logger =
      std::make_shared<spdlog::logger>("rampart", spdlog::sinks_init_list{stderr_sink, counting});
  logger->set_level(spdlog::level::info);
  spdlog::register_logger(logger);
  spdlog::set_default_logger(logger);
  auto& listeners = ::testing::UnitTest::GetInstance()->listeners();
  listeners.Append(new WarningCheck);
  return RUN_ALL_TESTS();
}
