// SPDX-License-Identifier: MIT
// Everything in hamilton except the opt-in GLM bridge (hamilton/glm.hpp).
#pragma once

#include "version.hpp"
#include "vec3.hpp"
#include "mat3.hpp"
#include "mat4.hpp"
#include "quat.hpp"
#include "functions.hpp"
#include "rotation.hpp"
#include "euler.hpp"
#include "interpolation.hpp"
#include "frames.hpp"
#include "io.hpp"
#include "batch.hpp"
#include "estimation.hpp"
#include "decompose.hpp"
