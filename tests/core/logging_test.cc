#include "cfplan/core/logging.h"

#include <gtest/gtest.h>
#include <spdlog/spdlog.h>

namespace cfplan {
namespace {

TEST(Logger, IsTheRegisteredCfplanLoggerAndQuietByDefault) {
  spdlog::logger& logger = Logger();
  EXPECT_EQ(logger.name(), kLoggerName);
  EXPECT_EQ(spdlog::get(kLoggerName).get(), &logger);
  EXPECT_EQ(&Logger(), &logger);  // one logger
  EXPECT_FALSE(logger.should_log(spdlog::level::debug));
}

TEST(SetLogLevel, ChangesWhatTheLibraryLogs) {
  const spdlog::level::level_enum before = Logger().level();
  SetLogLevel(spdlog::level::trace);
  EXPECT_TRUE(Logger().should_log(spdlog::level::trace));
  SetLogLevel(spdlog::level::err);
  EXPECT_FALSE(Logger().should_log(spdlog::level::warn));
  SetLogLevel(before);
}

}  // namespace
}  // namespace cfplan
