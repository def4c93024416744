#include "vehicle/single_track.h"

#include "common/errors.h"

namespace teleopsim::vehicle {

void SingleTrackParams::Validate() const {
  // Programmer errors: SingleTrackParams is built in code (paper Table I), not read from files.
  TELEOPSIM_CHECK(m > 0 && Iz > 0 && lf > 0 && lr > 0, "single-track mass/geometry must be > 0");
  TELEOPSIM_CHECK(C_alpha_f > 0 && C_alpha_r > 0, "cornering stiffness must be > 0");
  TELEOPSIM_CHECK(relaxation_m > 0, "relaxation length must be > 0");
  TELEOPSIM_CHECK(brake_bias >= 0 && brake_bias <= 1, "brake bias must be in [0, 1]");
  TELEOPSIM_CHECK(c_aero >= 0 && f_roll >= 0 && g > 0, "resistances must be >= 0, g > 0");
  TELEOPSIM_CHECK(v_floor_mps > 0 && v_floor_smooth_mps > 0, "speed floor must be > 0");
  TELEOPSIM_CHECK(accel_blend_mps2 > 0, "accel blend width must be > 0");
  TELEOPSIM_CHECK(zeta_min > 0 && zeta_min < 1, "zeta_min must be in (0, 1)");
}

}  // namespace teleopsim::vehicle
