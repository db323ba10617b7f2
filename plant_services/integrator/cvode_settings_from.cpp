#include "cvode_settings_from.hpp"

namespace cosim {

CvodeSettings cvode_settings_from(const Settings& s, CvodeSettings defaults) {
  CvodeSettings c = defaults;
  const Settings cv = s.child("cvode");
  c.rtol = cv.get_double("rtol", c.rtol);
  c.atol = cv.get_double("atol", c.atol);
  c.max_num_steps = cv.get_int("max_steps", c.max_num_steps);
  if (!(c.rtol > 0)) cv.fail("rtol", "must be > 0");
  if (!(c.atol > 0)) cv.fail("atol", "must be > 0");
  return c;
}

}  // namespace cosim
