#pragma once
/// @file The process's peak resident memory.

#include <cstddef>
#include <optional>

namespace strata::apps {

/// VmHWM of /proc/self/status [bytes]; nullopt where the kernel does not give it.
std::optional<std::size_t> peak_memory_bytes();

}  // namespace strata::apps
