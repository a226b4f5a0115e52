#include "cfplan/core/logging.h"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

namespace cfplan {

spdlog::logger& Logger() {
  // One logger for the program's lifetime; reuse one registered under the same name (an embedding
  // application may have created it with its own sinks).
  static const std::shared_ptr<spdlog::logger> logger = [] {
    std::shared_ptr<spdlog::logger> existing = spdlog::get(kLoggerName);
    if (existing) return existing;
    auto created = spdlog::stderr_color_mt(kLoggerName);
    created->set_level(spdlog::level::warn);
    created->set_pattern("cfplan: %l: %v");
    return created;
  }();
  return *logger;
}

void SetLogLevel(spdlog::level::level_enum level) { Logger().set_level(level); }

}  // namespace cfplan
