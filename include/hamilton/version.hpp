// SPDX-License-Identifier: MIT
// The one place the version is written; CMakeLists.txt reads it from here.
#pragma once

#define HAMILTON_VERSION_MAJOR 0
#define HAMILTON_VERSION_MINOR 2
#define HAMILTON_VERSION_PATCH 0

namespace hamilton {
/// The library version as major * 10000 + minor * 100 + patch.
inline constexpr int version = HAMILTON_VERSION_MAJOR * 10000 + HAMILTON_VERSION_MINOR * 100 +
                               HAMILTON_VERSION_PATCH;
}  // namespace hamilton
