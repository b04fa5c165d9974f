// SPDX-License-Identifier: MIT
// Everything in hamilton except four opt-in headers, left out because each pulls in a standard or
// third-party header that costs more to compile than the core (README "Include cost"):
//   <hamilton/io.hpp>        to_chars, to_string, from_chars, from_string (<charconv>, <string>)
//   <hamilton/iostream.hpp>  operator<< and operator>> (iostreams; includes io.hpp)
//   <hamilton/random.hpp>    random_rotation (<random>)
//   <hamilton/glm.hpp>       the GLM bridge (GLM)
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
#include "batch.hpp"
