// SPDX-License-Identifier: MIT
// Everything in hamilton except three opt-in headers, left out because each costs more to compile
// than the rest of the library together (README "Include cost"):
//   <hamilton/random.hpp>    random_rotation (needs <random>)
//   <hamilton/iostream.hpp>  operator<< and operator>> (need iostreams); to_chars, to_string,
//                            from_chars and from_string are here, in io.hpp
//   <hamilton/glm.hpp>       the GLM bridge (needs GLM)
#pragma once

#include "version.hpp"
#include "config.hpp"
#include "vec3.hpp"
#include "mat3.hpp"
#include "mat4.hpp"
#include "quat.hpp"
#include "functions.hpp"
#include "rotation.hpp"
#include "euler.hpp"
#include "interpolation.hpp"
#include "frames.hpp"
#include "parse_result.hpp"
#include "io.hpp"
#include "batch.hpp"
