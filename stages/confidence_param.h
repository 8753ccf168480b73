// The `confidence` parameter of the stages that give intervals (ensemble,
// variability, lmpm_fit): the same row everywhere, only its doc differs.
#pragma once

#include <string>
#include <utility>

#include "stages/stage.h"

namespace ppipe::stages {

inline ParamSpec confidence_param(std::string doc) {
  return {.name = "confidence",
          .type = ParamType::Float,
          .default_value = 0.95,
          .min = 0.0,
          .min_inclusive = false,
          .max = 1.0,
          .max_inclusive = false,
          .doc = std::move(doc)};
}

}  // namespace ppipe::stages
