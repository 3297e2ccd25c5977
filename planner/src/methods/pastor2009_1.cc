// pastor2009-1: one demonstration at the middle target, retargeted without the (g - y0)
// amplification (Hoffmann et al. 2009, Pastor et al. 2009).
#include "common.h"

namespace furrow::generalize {

std::unique_ptr<Method> pastor2009_1() {
  return std::make_unique<detail::SingleDemo>("pastor2009-1", dmp::Formulation::kPastor2009);
}

}  // namespace furrow::generalize
