#pragma once
/// @file
/// The one spdlog logger of cfplan (CONTRIBUTING.md, Conventions: logging). The library logs to it
/// at debug/trace and never prints to stdout; applications choose its level (`-v`, `--quiet`).

#include <memory>

#include <spdlog/logger.h>

namespace cfplan {

/// Name of the library's logger in spdlog's registry.
inline constexpr const char* kLoggerName = "cfplan";

/// The library's logger "cfplan", created on first use with a thread-safe stderr sink and level
/// `warn`. Safe to call from any thread.
/// @returns a logger that lives until program exit.
spdlog::logger& Logger();

/// Sets the level of the library's logger (apps: `-v` debug, `-vv` trace, `--quiet` error).
void SetLogLevel(spdlog::level::level_enum level);

}  // namespace cfplan
