// conventional-1: the paper's conventional DMP from one demonstration at the middle target,
// retargeted with Ijspeert's (g - y0) scaling (paper Eq. 2; Ijspeert et al. 2013).
#include "common.h"

namespace furrow::generalize {

std::unique_ptr<Method> conventional_1() {
  return std::make_unique<detail::SingleDemo>("conventional-1", dmp::Formulation::kIjspeert);
}

}  // namespace furrow::generalize
